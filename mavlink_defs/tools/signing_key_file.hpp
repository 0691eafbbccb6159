// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// MAVLink signing key files and the wall clock for signing, on a host
// (Linux). The signing itself is in perch/mavlink/signing.hpp.
//
// Key file format: a text file holding the 32-byte secret key as 64
// hexadecimal digits on one line (upper or lower case, as `xxd -p -c32`
// prints it); blank lines and lines starting with '#' are ignored; at most
// 4096 bytes. A key set up from a passphrase, as MAVProxy's
// `signing setup PASSPHRASE` does it, is SHA-256 of the passphrase's bytes:
// `perch-mav keygen --passphrase-stdin FILE` writes that key's file, so the
// same passphrase gives perch and MAVProxy (and ArduPilot, which stores the
// key MAVProxy sends it) the same key.
//
// The loader never prints or returns the key in a message: errors name the
// file, the line and the problem only.
#include <cstdint>
#include <string>
#include <string_view>

#include "perch/mavlink/signing.hpp"

namespace perch::mav {

inline constexpr size_t kMaxSigningKeyFileBytes = 4096;

struct SigningKeyLoad {
  SigningKey key;
  std::string error;    ///< empty on success: "signing key file F: line 2: ..."
  std::string warning;  ///< e.g. readable by others (the key is still loaded)
  bool ok() const { return error.empty(); }
};

/// Reads a key file (see above). Refuses anything but a regular file (a
/// FIFO or a device would block or never end), files over the size limit,
/// malformed lines and the all-zero key; warns when group or others may
/// read the file.
SigningKeyLoad load_signing_key_file(const std::string& path);

/// The key of a passphrase as MAVProxy derives it: SHA-256 of its bytes.
SigningKey signing_key_from_passphrase(std::string_view passphrase);

/// Writes key to a new file (mode 0600, refusing to overwrite one) in the
/// format above. Returns an error naming the file, or "" on success.
std::string write_signing_key_file(const std::string& path, const SigningKey& key);

/// Adds the messages of a comma-separated list to the ones config accepts
/// unsigned (and so sets UnsignedPolicy::kAcceptListed): message names of
/// the XML (HEARTBEAT), RADIO_STATUS (109) and RADIO (166), which the radios
/// that cannot sign send and ArduPilot accepts unsigned, even though the XML
/// defines neither, or message ids (109). "" or "refuse" adds none. Returns
/// "" or the problem, naming the entry ("'HEARBEAT' is not a message name
/// or id").
std::string accept_unsigned_list(std::string_view list, SigningConfig& config);

/// Signing timestamp of the wall clock now [10 us since 2015-01-01 UTC].
uint64_t signing_timestamp_now();

}  // namespace perch::mav
