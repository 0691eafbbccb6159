// SPDX-License-Identifier: BSD-3-Clause
// --signing-key FILE and --accept-unsigned LIST, shared by run, mission and
// doctor: the key file read with the one loader (mavlink_defs/tools,
// signing_key_file.hpp), the unsigned policy, and the signing clock started
// at wall time. The key never leaves the returned configuration: messages
// name the file, the line and the problem only.
#pragma once

#include <functional>
#include <optional>
#include <set>
#include <string>

#include "args.hpp"
#include "perch/companion/endpoint.hpp"

namespace perch::companion {

// Exit status of run, mission and doctor when --signing-key cannot be used
// (missing, unreadable or malformed file, all-zero key, bad
// --accept-unsigned entry): the service must not fly unsigned by mistake.
inline constexpr int kExitBadSigningKey = 5;

inline const std::set<std::string> kSigningValues{"signing-key", "accept-unsigned"};

// nullopt without --signing-key; an error naming the file and line (or the
// --accept-unsigned entry). A warning (key file readable by others) goes to
// `warn`. The signing timestamp starts at the wall clock.
Expected<std::optional<EndpointSigning>> signing_from_args(
    const cli::Args& args, const std::function<void(const std::string&)>& warn);

// "signing on (key file F, link id 0, unsigned refused)" or "... unsigned
// accepted for HEARTBEAT,RADIO_STATUS": what a console says at start.
std::string describe_signing(const cli::Args& args, const EndpointSigning& s);

}  // namespace perch::companion
