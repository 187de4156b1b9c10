// The diagnostic key convention: prefixed numeric keys are sorted out, everything else kept.
#include <gtest/gtest.h>

#include <cmath>

#include "asu_telemetry/health_keys.h"

namespace asu::telemetry {
namespace {

TEST(HealthKeys, SortsByPrefix) {
  NodeHealth h;
  SortHealthValues({{"rate_hz/frames", "29.97"},
                    {"latency_ms/integrate", "2.5"},
                    {"dropped/no_transform", "3"},
                    {"rejected/bad_encoding", "1"},
                    {"blocks", "2058"},
                    {"rate_hz/broken", "fast"},
                    {"dropped/negative", "-1"},
                    {"dropped/fraction", "1.5"},
                    {"rate_hz/", "1"},
                    {"latency_ms/odd", "nan"}},
                   &h);
  ASSERT_EQ(h.rates_hz.size(), 1u);
  EXPECT_EQ(h.rates_hz[0].name, "frames");
  EXPECT_DOUBLE_EQ(h.rates_hz[0].value, 29.97);
  ASSERT_EQ(h.latencies_ms.size(), 2u);
  EXPECT_TRUE(std::isnan(h.latencies_ms[1].value));
  ASSERT_EQ(h.dropped.size(), 1u);
  EXPECT_EQ(h.dropped[0].count, 3);
  ASSERT_EQ(h.rejected.size(), 1u);
  // Not a number, not a count, or an empty name: kept as plain values, in order.
  ASSERT_EQ(h.values.size(), 5u);
  EXPECT_EQ(h.values[0].first, "blocks");
  EXPECT_EQ(h.values[1].first, "rate_hz/broken");
  EXPECT_EQ(h.values[4].first, "rate_hz/");
  EXPECT_EQ(TotalDropped(h), 3);
  EXPECT_EQ(TotalRejected(h), 1);
}

TEST(HealthKeys, KeyValuesInvertSorting) {
  NodeHealth h;
  h.rates_hz = {{"frames", 30.0}};
  h.latencies_ms = {{"integrate", 2.5}};
  h.dropped = {{"no_transform", 3}};
  h.rejected = {{"bad_encoding", 0}};
  h.values = {{"blocks", "2058"}};
  NodeHealth back;
  SortHealthValues(HealthKeyValues(h), &back);
  ASSERT_EQ(back.rates_hz.size(), 1u);
  EXPECT_DOUBLE_EQ(back.rates_hz[0].value, 30.0);
  EXPECT_DOUBLE_EQ(back.latencies_ms[0].value, 2.5);
  EXPECT_EQ(back.dropped[0].count, 3);
  EXPECT_EQ(back.rejected[0].count, 0);
  EXPECT_EQ(back.values, h.values);
}

TEST(HealthKeys, FormatsNumbers) {
  EXPECT_EQ(FormatHealthNumber(12.0), "12");
  EXPECT_EQ(FormatHealthNumber(0.5), "0.5");
  EXPECT_EQ(FormatHealthNumber(29.97), "29.97");
  EXPECT_EQ(FormatHealthNumber(std::nan("")), "nan");
  EXPECT_STREQ(HealthLevelName(HealthLevel::kError), "ERROR");
}

}  // namespace
}  // namespace asu::telemetry
