// The one mapping from backend names to backends (regrasp/experiments/backend_by_name.hpp), as
// `--backend`, the Python module and saved roadmaps use it.
#include <gtest/gtest.h>

#include "model_fixtures.hpp"
#include "regrasp/experiments/backend_by_name.hpp"
#include "regrasp/model/input_error.hpp"

namespace regrasp {
namespace {

TEST(BackendByName, NamesEachBackendAndRefusesOthers) {
  const Problem p = test::problem_with_radius(test::rectangle_4x2(), "1/10");
  EXPECT_EQ(make_backend("exact")->checker(p)->name(), "exact");
  EXPECT_TRUE(make_backend("exact")->checker(p)->motion_validator(0.1)->continuous());
  EXPECT_EQ(make_backend("sampled", 0.5)->checker(p)->name(), "sampled");
  EXPECT_FALSE(make_backend("sampled")->checker(p)->motion_validator(0.1)->continuous());
  try {
    (void)make_backend("Exact");
    ADD_FAILURE() << "a name in another case is not a backend";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "backend: \"Exact\" is not a backend; use \"exact\" or \"sampled\"");
  }
  EXPECT_THROW((void)make_backend("sampled", 1.0), InputError);
  // The exact backend's limits are checked as ExactBackend checks them.
  EXPECT_THROW((void)make_backend("exact", 0.95, exact::ExactOptions{16, 64, 40, 200000}), InputError);
  EXPECT_EQ(
      dynamic_cast<const exact::ExactBackend&>(*make_backend("exact", 0.95, exact::ExactOptions{64, 100, 40, 200000}))
          .options()
          .max_precision,
      100);
}

}  // namespace
}  // namespace regrasp
