// The main of the rendering tests: Google Test's, except that a run whose tests were all skipped
// (no OpenGL context that can run them) exits with 125, which ctest reports as skipped.
#include <gtest/gtest.h>

int main(int argc, char** argv)
{
  ::testing::InitGoogleTest(&argc, argv);
  const int rc = RUN_ALL_TESTS();
  const ::testing::UnitTest& run = *::testing::UnitTest::GetInstance();
  if (rc == 0 && run.test_to_run_count() > 0 && run.skipped_test_count() == run.test_to_run_count())
  {
    return 125;
  }
  return rc;
}
