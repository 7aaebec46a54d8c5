#include "fingerprint.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace ddg {
namespace {

TEST(Fingerprint, TheSameBytesGiveTheSameFingerprintAndAnyChangedByteAnother) {
  std::string obj;
  for (int k = 0; k < 200; ++k) obj += "v " + std::to_string(k) + " " + std::to_string(k * k % 17) + " 0.5\n";
  obj += "f 1 2 3\n";
  const std::uint64_t original = fingerprint(obj);
  EXPECT_EQ(fingerprint(std::string(obj)), original);
  std::set<std::uint64_t> seen{original};
  for (std::size_t i = 0; i < obj.size(); ++i) {  // every byte: in the whole words and in the last partial one
    std::string changed = obj;
    changed[i] = char(changed[i] ^ 1);
    EXPECT_TRUE(seen.insert(fingerprint(changed)).second) << "byte " << i;
  }
  // The length counts: zero bytes appended, or the last byte dropped, are other files.
  EXPECT_TRUE(seen.insert(fingerprint(obj + '\0')).second);
  EXPECT_TRUE(seen.insert(fingerprint(obj + std::string(8, '\0'))).second);
  EXPECT_TRUE(seen.insert(fingerprint(std::string_view(obj).substr(0, obj.size() - 1))).second);
  EXPECT_TRUE(seen.insert(fingerprint("")).second);
}

TEST(Fingerprint, IsTheSameOnEveryPlatform) {
  // A link made in one browser names its file by this value, and the suite runs natively and in
  // WebAssembly: both must compute this one (it is the function's value, fixed when it was written).
  EXPECT_EQ(fingerprint("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"), 0x5B8965E4A41D420Dull);
}

}  // namespace
}  // namespace ddg
