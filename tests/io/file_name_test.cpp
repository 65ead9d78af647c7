// sanitized_file_name: any text becomes a name file_name_problem accepts, and distinct long texts
// stay distinct.
#include "io/file_name.h"

#include <gtest/gtest.h>

namespace gs {
namespace {

TEST(SanitizedFileName, KeepsPlainNamesAndReplacesTheRest) {
  EXPECT_EQ(sanitized_file_name("solver.dt=1.0e-5,body.center=[0, 0, 0.01]"),
            "solver.dt=1.0e-5_body.center=_0__0__0.01_");
  EXPECT_EQ(sanitized_file_name("../up"), "_._up");
  EXPECT_EQ(sanitized_file_name("a/b\nc\x01"), "a_b_c_");
  for (const char* text : {"../up", ".hidden", "a/b", "x\ty", "\xc3\xa9t\xc3\xa9"})
    EXPECT_EQ(file_name_problem(sanitized_file_name(text)), "") << text;
}

TEST(SanitizedFileName, LongTextsAreCutAndStayDistinct) {
  const std::string a(300, 'a');
  std::string b = a;
  b.back() = 'b';
  const std::string na = sanitized_file_name(a), nb = sanitized_file_name(b);
  EXPECT_EQ(na.size(), kMaxFileNameStem);
  EXPECT_NE(na, nb);
  EXPECT_EQ(file_name_problem(na), "");
  EXPECT_EQ(na.substr(0, 20), a.substr(0, 20));
}

}  // namespace
}  // namespace gs
