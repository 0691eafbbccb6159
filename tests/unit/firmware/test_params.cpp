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

}  // namespace
}  // namespace perch::fw
