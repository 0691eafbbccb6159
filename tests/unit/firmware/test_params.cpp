// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "perch/fw/params.hpp"

namespace perch::fw {
namespace {

TEST(FwParams, DefaultsAndIterationByIndex) {
  ParamSet p;
  for (size_t i = 0; i < kParamCount; ++i) {
    const ParamInfo* info = param_info_at(i);
    ASSERT_NE(info, nullptr);
    EXPECT_EQ(static_cast<size_t>(info->id), i);
    EXPECT_LE(std::strlen(info->name), kParamNameMax) << info->name;
    EXPECT_EQ(std::strncmp(info->name, "PLND_", 5), 0) << info->name;
    EXPECT_GT(std::strlen(info->description), 10u) << info->name;
    EXPECT_EQ(p.get(info->id), info->default_value) << info->name;
    ParamId found{};
    ASSERT_TRUE(find_param(info->name, &found));
    EXPECT_EQ(found, info->id);
  }
  EXPECT_EQ(param_info_at(kParamCount), nullptr);
  EXPECT_FLOAT_EQ(p.get(ParamId::kNoiseFrac), 0.02f);
}

TEST(FwParams, SetRefusesOutOfRangeWithReasonAndKeepsTheValue) {
  ParamSet p;
  EXPECT_EQ(p.set("PLND_NSE_FRAC", 0.05f), ParamError::kOk);
  EXPECT_FLOAT_EQ(p.get(ParamId::kNoiseFrac), 0.05f);
  EXPECT_EQ(p.set("PLND_NSE_FRAC", 0.9f), ParamError::kAboveMax);
  EXPECT_EQ(p.set("PLND_NSE_FRAC", -0.1f), ParamError::kBelowMin);
  EXPECT_EQ(p.set("PLND_NSE_FRAC", std::numeric_limits<float>::quiet_NaN()),
            ParamError::kNotFinite);
  EXPECT_FLOAT_EQ(p.get(ParamId::kNoiseFrac), 0.05f);
  EXPECT_EQ(p.set("PLND_RET_MAX", 2.5f), ParamError::kNotWhole);
  EXPECT_EQ(p.set("PLND_RET_MAX", 3.0f), ParamError::kOk);
  EXPECT_EQ(p.get_int(ParamId::kRetryMax), 3);
  EXPECT_EQ(p.set("PLND_NOPE", 1.0f), ParamError::kUnknownName);
  EXPECT_EQ(p.set_at(kParamCount, 1.0f), ParamError::kBadIndex);
  EXPECT_STREQ(to_string(ParamError::kAboveMax), "value above maximum");
}

TEST(FwParams, FindsSixteenCharacterNamesWithoutTerminator) {
  // MAVLink param_id is char[16], not NUL-terminated when full.
  char id[16];
  std::memcpy(id, "PLND_EST_MODE\0\0\0", 16);
  ParamId found{};
  ASSERT_TRUE(find_param(id, &found));
  EXPECT_EQ(found, ParamId::kEstMode);
  EXPECT_FALSE(find_param("PLND_EST_MOD", &found));
  EXPECT_FALSE(find_param("PLND_EST_MODEX", &found));
}

// The two names that read like ArduPilot's (PLND_YAW_ALIGN is its sensor yaw
// in cdeg, PLND_LAG its sensor lag) are gone from the table, and each former
// name leads to its replacement, which is in the table.
TEST(FwParams, FormerNamesAreNotInTheTableAndNameTheirReplacement) {
  ParamId found{};
  EXPECT_FALSE(find_param("PLND_YAW_ALIGN", &found));
  EXPECT_FALSE(find_param("PLND_LAG_S", &found));
  EXPECT_STREQ(renamed_param("PLND_YAW_ALIGN"), "PLND_YAW_TO_PAD");
  EXPECT_STREQ(renamed_param("PLND_LAG_S"), "PLND_FIXED_LAG_S");
  ASSERT_TRUE(find_param("PLND_YAW_TO_PAD", &found));
  EXPECT_EQ(found, ParamId::kYawToPad);
  ASSERT_TRUE(find_param("PLND_FIXED_LAG_S", &found));
  EXPECT_EQ(found, ParamId::kFixedLagS);
  for (const ParamRename& r : kRenamedParams)
    EXPECT_TRUE(find_param(r.new_name, &found)) << r.new_name;
  EXPECT_EQ(renamed_param("PLND_YAW_ALIGNX"), nullptr);
  EXPECT_EQ(renamed_param("PLND_LAG"), nullptr);
  EXPECT_EQ(renamed_param("PLND_EST_MODE"), nullptr);
  static_assert(renamed_param("PLND_LAG_S") != nullptr, "usable at compile time");
}

}  // namespace
}  // namespace perch::fw
