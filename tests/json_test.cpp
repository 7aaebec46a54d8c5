// The JSON writer of the bench report and the page's state.
#include "json.h"

#include <cstdlib>
#include <cstdint>
#include <limits>

#include <gtest/gtest.h>

#include "random.h"

namespace ddg {
namespace {

TEST(Json, NestsWithCommasWhereTheyBelong) {
  JsonWriter j;
  j.beginObject().field("a", 1).key("b").beginArray().value(true).null().beginObject().endObject().endArray().field(
      "c", "x");
  EXPECT_EQ(j.endObject().text(), R"({"a":1,"b":[true,null,{}],"c":"x"})");
}

TEST(Json, StringsAreEscaped) {
  JsonWriter j;
  j.value(std::string_view("a\"b\\c\nd\x01 é", 11));
  EXPECT_EQ(j.text(), "\"a\\\"b\\\\c\\nd\\u0001 é\"");
}

TEST(Json, NumbersReadBackToTheSameDoubleAndNeverAsNaN) {
  Random rng(3);
  for (int i = 0; i < 10000; ++i) {
    const double x = std::ldexp(rng.uniform(-1.0, 1.0), int(rng.uniform(-1000, 1000)));
    JsonWriter j;
    j.value(x);
    EXPECT_EQ(std::strtod(j.text().c_str(), nullptr), x) << j.text();
  }
  for (double x : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                   -std::numeric_limits<double>::infinity()}) {
    JsonWriter j;
    j.value(x);
    EXPECT_EQ(j.text(), "null");
  }
  JsonWriter j;
  j.value(0.1).value(-0.0).value(std::uint64_t(1) << 40);
  EXPECT_EQ(j.text(), "0.1,-0,1099511627776");
}

}  // namespace
}  // namespace ddg
