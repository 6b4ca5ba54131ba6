// Tests that read ../shared/data (the public example inputs, which CI places beside the
// clone) skip with a message when it is absent, instead of failing on a machine that has
// only this repository.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>

#define DRLAB_REQUIRE_SHARED_DATA()                             \
  if (!std::filesystem::exists(DRLAB_SHARED_DATA "/superior.poly")) \
  GTEST_SKIP() << "no shared data at " DRLAB_SHARED_DATA
