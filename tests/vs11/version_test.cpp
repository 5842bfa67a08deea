#include <gtest/gtest.h>

#include <string>

#include "vs11/version.hpp"

TEST(Vs11Version, ReportsSemver) { EXPECT_EQ(std::string(vs11::libraryVersion()), "0.1.0"); }
