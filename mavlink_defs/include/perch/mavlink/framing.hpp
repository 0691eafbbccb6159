// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The framing runtime: checksum, encoder, parser and signing. Included by the
// generated perch/mavlink/messages.hpp; most code includes that instead.
#include "perch/mavlink/crc.hpp"
#include "perch/mavlink/encoder.hpp"
#include "perch/mavlink/parser.hpp"
#include "perch/mavlink/sha256.hpp"
#include "perch/mavlink/signing.hpp"
#include "perch/mavlink/wire.hpp"
