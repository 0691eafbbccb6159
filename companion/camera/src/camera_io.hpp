// SPDX-License-Identifier: BSD-3-Clause
// The entry point of the camera I/O module (perch_camera_io.so,
// camera_io_module.cpp), loaded by open_source() with dlopen on first use.
// The module and the library that loads it are built together from one
// tree: the C++ types in the signature are the same on both sides. The
// version suffix changes with any change of the signature.
#pragma once

#include <memory>
#include <string>

#include "perch/companion/frame_source.hpp"

namespace perch::companion {

inline constexpr const char* kCameraIoModule = "perch_camera_io.so";
inline constexpr const char* kCameraIoEntry = "perch_camera_io_open_v1";
// Where the install puts the module (<libdir>/perch), as configured; kept as
// one string in the program so that an install check can find it.
extern const char kCameraIoInstallDir[];

}  // namespace perch::companion

// Opens a V4L2 device, a video file or an image folder: true and *source,
// or false and *error (naming the spec and what is wrong). Defined by the
// module; the camera library finds it with dlsym, the fuzzer links it.
extern "C" bool perch_camera_io_open_v1(const std::string& spec,
                                        const perch::companion::SourceOptions& options,
                                        std::unique_ptr<perch::companion::FrameSource>* source,
                                        std::string* error);

namespace perch::companion {
using CameraIoOpen = decltype(&perch_camera_io_open_v1);
}  // namespace perch::companion
