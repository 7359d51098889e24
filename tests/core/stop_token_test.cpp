// StopToken: a default token never stops; a token over a flag stops once the flag is set and
// reports its value.
#include "memshell/core/stop_token.h"

#include <gtest/gtest.h>

namespace memshell {
namespace {

TEST(StopToken, DefaultNeverStops) {
  const StopToken t;
  EXPECT_FALSE(t.stop_requested());
  EXPECT_NO_THROW(t.throw_if_stopped());
}

TEST(StopToken, StopsWhenItsFlagIsSetAndCarriesTheReason) {
  std::atomic<int> flag{0};
  const StopToken t(&flag);
  const StopToken copy = t;  // copies observe the same flag
  EXPECT_NO_THROW(t.throw_if_stopped());
  flag = 15;
  EXPECT_TRUE(copy.stop_requested());
  try {
    copy.throw_if_stopped();
    ADD_FAILURE() << "no Interrupted";
  } catch (const Interrupted& e) {
    EXPECT_EQ(e.reason(), 15);
  }
  flag = 0;
  EXPECT_FALSE(t.stop_requested());
}

}  // namespace
}  // namespace memshell
