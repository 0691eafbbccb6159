// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target for the MAVLink parser, unsigned and signed. Feeds
// arbitrary bytes one at a time and checks, for every frame the parser
// delivers:
//   * it is a message of the table;
//   * decoding it and encoding it again gives a frame that parses back to
//     the same header fields and the same zero-filled payload;
// and, at the end, that the counters account for every byte and that
// feed() (the bulk path) delivered exactly the same frames and counters as
// one push() per byte.
// The same bytes also go through a parser with signing (the key of the
// committed signed corpus, HEARTBEAT accepted unsigned): it must deliver
// only authenticated frames or listed unsigned ones, with timestamps rising
// per stream, and exactly the open parser's frames less those it refused
// (a refused frame is consumed whole, so both stay aligned).
// Any violation traps, so libFuzzer reports it with the input.
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "perch/mavlink/messages.hpp"

namespace {

using namespace perch::mav;

void check(bool ok) {
  if (!ok) __builtin_trap();
}

size_t wire_length(const Frame& f) {
  const size_t header = f.version == 2 ? kV2HeaderLength : kV1HeaderLength;
  return header + f.payload_length + kChecksumLength + (f.is_signed ? kSignatureLength : 0);
}

void check_reencode(const Frame& f) {
  uint8_t out[kMaxUnsignedFrameLength];
  const FrameHeader header{f.sequence, f.system_id, f.component_id, f.msgid};
  const size_t n =
      encode_frame(header, f.info->crc_extra, f.payload, f.info->max_length, out, sizeof(out));
  check(n != 0);
  Parser again;
  const Frame* g = nullptr;
  for (size_t i = 0; i < n; ++i) {
    const Frame* r = again.push(out[i]);
    check(r == nullptr || i + 1 == n);
    if (r != nullptr) g = r;
  }
  check(g != nullptr);
  check(g->msgid == f.msgid && g->sequence == f.sequence && g->system_id == f.system_id &&
        g->component_id == f.component_id);
  check(std::memcmp(g->payload, f.payload, f.info->max_length) == 0);
  // Typed decode of every message: unpack then pack reproduces the payload.
  check(visit(*g, [&](const auto& msg) {
    uint8_t packed[sizeof(f.payload)];
    msg.pack(packed);
    check(std::memcmp(packed, f.payload, f.info->max_length) == 0);
  }));
}

SigningConfig fuzz_signing_config() {
  // sha256("perch signing test"), the key of corpus/signed_*.bin.
  static constexpr uint8_t kKey[32] = {0xF3, 0x02, 0x43, 0xC6, 0xCF, 0x41, 0xE2, 0x86,
                                       0x4F, 0x7E, 0x68, 0x88, 0x2F, 0x83, 0x8E, 0x2F,
                                       0xA2, 0x3E, 0xF5, 0x5A, 0x79, 0x8A, 0x5E, 0x25,
                                       0x6E, 0x64, 0x82, 0xF2, 0x55, 0x86, 0x97, 0xA7};
  SigningConfig c;
  std::memcpy(c.key.bytes, kKey, sizeof kKey);
  c.accept_unsigned(Heartbeat::kId);
  return c;
}

// Last authenticated timestamp per stream seen by the signed parser.
struct StreamLog {
  struct Entry {
    uint8_t sys, comp, link;
    uint64_t t;
  };
  Entry entries[Signing::kMaxStreams];
  size_t count = 0;

  void record(const Frame& f) {
    for (size_t i = 0; i < count; ++i) {
      Entry& e = entries[i];
      if (e.sys == f.system_id && e.comp == f.component_id && e.link == f.link_id) {
        check(f.signature_timestamp > e.t);
        e.t = f.signature_timestamp;
        return;
      }
    }
    check(count < Signing::kMaxStreams);
    entries[count++] = {f.system_id, f.component_id, f.link_id, f.signature_timestamp};
  }
};

void check_signed(const uint8_t* data, size_t size, const ParserStats& open) {
  // Local time 2026-12-19 18:00 UTC, that of the corpus's timestamps.
  Signing signing(fuzz_signing_config(), 37763280000000ULL);
  Parser parser;
  parser.set_signing(&signing);
  StreamLog log;
  uint64_t frame_bytes = 0;
  for (size_t i = 0; i < size; ++i) {
    for (const Frame* f = parser.push(data[i]); f != nullptr; f = parser.poll()) {
      check(f->authenticated ? f->is_signed : signing.accepts_unsigned(f->msgid));
      if (f->authenticated) log.record(*f);
      frame_bytes += wire_length(*f);
    }
  }
  const ParserStats s = parser.stats();
  check(s.frames() + s.signing_refused() == open.frames());
  check(s.crc_errors == open.crc_errors && s.unknown_ids == open.unknown_ids &&
        s.bad_incompat_flags == open.bad_incompat_flags && s.bytes_in == open.bytes_in);
  check(signing.stream_count() == log.count);
  parser.reset();
  check(frame_bytes + parser.stats().bytes_discarded == s.bytes_in);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Parser parser;
  uint64_t frame_bytes = 0;
  for (size_t i = 0; i < size; ++i) {
    for (const Frame* f = parser.push(data[i]); f != nullptr; f = parser.poll()) {
      check(f->info != nullptr && kMessageTable.find(f->msgid) == f->info);
      check(!f->authenticated);
      frame_bytes += wire_length(*f);
      check_reencode(*f);
    }
  }
  Parser bulk;
  uint64_t bulk_frame_bytes = 0;
  bulk.feed(data, size, [&](const Frame& f) { bulk_frame_bytes += wire_length(f); });
  const ParserStats s = parser.stats();
  const ParserStats b = bulk.stats();
  check(b.frames_v1 == s.frames_v1 && b.frames_v2 == s.frames_v2 &&
        b.signed_frames == s.signed_frames && b.crc_errors == s.crc_errors &&
        b.unknown_ids == s.unknown_ids && b.long_payloads == s.long_payloads &&
        b.bad_incompat_flags == s.bad_incompat_flags && b.rescan_rejects == s.rescan_rejects &&
        b.bytes_discarded == s.bytes_discarded && b.bytes_in == s.bytes_in);
  check(bulk_frame_bytes == frame_bytes);
  check(s.bytes_in == size);
  check(frame_bytes + s.bytes_discarded <= s.bytes_in);
  check_signed(data, size, s);
  parser.reset();
  check(frame_bytes + parser.stats().bytes_discarded == s.bytes_in);
  return 0;
}
