// SPDX-License-Identifier: BSD-3-Clause
#include "signing_option.hpp"

#include "signing_key_file.hpp"

namespace perch::companion {

Expected<std::optional<EndpointSigning>> signing_from_args(
    const cli::Args& args, const std::function<void(const std::string&)>& warn) {
  if (!args.has("signing-key")) {
    if (args.has("accept-unsigned")) {
      return make_error(
          "--accept-unsigned needs --signing-key (without a key every frame is "
          "accepted)");
    }
    return std::optional<EndpointSigning>();
  }
  const mav::SigningKeyLoad load = mav::load_signing_key_file(args.get("signing-key"));
  if (!load.ok()) return make_error("--signing-key: " + load.error);
  if (!load.warning.empty() && warn) warn("warning: " + load.warning);
  EndpointSigning s;
  s.config.key = load.key;
  s.config.link_id = 0;  // the companion has one link
  const std::string problem = mav::accept_unsigned_list(args.get("accept-unsigned"), s.config);
  if (!problem.empty()) return make_error("--accept-unsigned: " + problem);
  s.start_timestamp = mav::signing_timestamp_now();
  return std::optional<EndpointSigning>(s);
}

std::string describe_signing(const cli::Args& args, const EndpointSigning& s) {
  std::string unsigned_policy = "every unsigned frame refused";
  if (s.config.unsigned_policy == mav::UnsignedPolicy::kAcceptListed) {
    unsigned_policy = "unsigned frames accepted only for " + args.get("accept-unsigned");
  }
  return "signing on: key from " + args.get("signing-key") + ", link id " +
         std::to_string(s.config.link_id) + ", every frame sent signed, " + unsigned_policy;
}

}  // namespace perch::companion
