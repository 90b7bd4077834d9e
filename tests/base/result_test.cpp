// The one result type: a value or a message, never both, and a failure that can't be ignored.

#include <base/result.h>

#include <memory>
#include <string>

#include <gtest/gtest.h>

namespace posable {
namespace {

Result<int> parse_digit(char c) {
  if (c < '0' || c > '9') return Result<int>::failure(std::string("'") + c + "' is not a digit");
  return c - '0';
}

TEST(Result, CarriesAValueOrAMessage) {
  const Result<int> seven = parse_digit('7');
  ASSERT_TRUE(seven.ok());
  EXPECT_TRUE(static_cast<bool>(seven));
  EXPECT_EQ(seven.value(), 7);
  EXPECT_TRUE(seven.message().empty());
  EXPECT_TRUE(seven.status().ok());

  const Result<int> x = parse_digit('x');
  ASSERT_FALSE(x.ok());
  EXPECT_EQ(x.message(), "'x' is not a digit");
  const Status s = x.status();
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(s.message(), x.message());
  const Result<std::string> passed_on = Result<std::string>::failure(s);
  EXPECT_EQ(passed_on.message(), x.message());
}

TEST(Result, HoldsMoveOnlyValues) {
  Result<std::unique_ptr<int>> r = std::make_unique<int>(3);
  ASSERT_TRUE(r.ok());
  const std::unique_ptr<int> taken = std::move(r).value();
  EXPECT_EQ(*taken, 3);
}

TEST(Status, DefaultIsSuccess) {
  const Status fine;
  EXPECT_TRUE(fine.ok());
  EXPECT_TRUE(fine.message().empty());
  const Status bad = Status::failure("disk full");
  EXPECT_FALSE(static_cast<bool>(bad));
  EXPECT_EQ(bad.message(), "disk full");
}

}  // namespace
}  // namespace posable
