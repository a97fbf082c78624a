#include "hipan/core/progress.h"

#include <gtest/gtest.h>

namespace hipan {

TEST(Progress, RateCountsOnlyThisProcesssWork) {
  // a run resumed at 1000 of 2000 that did 10 more in 20 s: 0.5 it/s, 990 left -> 33 min
  EXPECT_EQ(format_progress("train", 1010, 2000, 1000, "it", 20.0, false),
            "train: 1010/2000 it | 0.5 it/s | eta 33m00s");
  // a fresh run: everything counts
  EXPECT_EQ(format_progress("train", 10, 20, 0, "it", 5.0, false), "train: 10/20 it | 2.0 it/s | eta 5.0s");
}

TEST(Progress, FinalLineShowsTheTimeTaken) {
  EXPECT_EQ(format_progress("eval", 4, 4, 0, "episodes", 3725.0, true),
            "eval: 4/4 episodes | 0.0 episodes/s | took 1h02m");
}

TEST(Progress, NoRateYetGivesNoEta) {
  EXPECT_EQ(format_progress("x", 5, 9, 5, "it", 3.0, false), "x: 5/9 it | 0.0 it/s | eta --");
}

TEST(Progress, WallCapNoteCountsDownTheBudget) {
  EXPECT_EQ(wall_cap_note(3600.0, 3.0), ", wall cap in 2h00m");
  EXPECT_EQ(wall_cap_note(4000.0, 1.0), ", wall cap in 0.0s");
  EXPECT_EQ(wall_cap_note(10.0, 0.0), "");
  EXPECT_EQ(wall_cap_note(10.0, 1e9), "") << "the trainers' default: no cap";
}

}  // namespace hipan
