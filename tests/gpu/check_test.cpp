#include <gtest/gtest.h>

#include <string>

#include "engine/gpu/check.hpp"

using skinview::gpu::VulkanError;
using skinview::gpu::vkResultName;

namespace {
VkResult returns(VkResult r) { return r; }
}  // namespace

TEST(VkResultName, NamesKnownAndUnknownResults) {
  EXPECT_STREQ(vkResultName(VK_SUCCESS), "VK_SUCCESS");
  EXPECT_STREQ(vkResultName(VK_ERROR_DEVICE_LOST), "VK_ERROR_DEVICE_LOST");
  EXPECT_STREQ(vkResultName(VK_ERROR_OUT_OF_DATE_KHR), "VK_ERROR_OUT_OF_DATE_KHR");
  EXPECT_EQ(std::string(vkResultName(static_cast<VkResult>(-123456))), "VkResult(-123456)");
}

TEST(VkCheck, PassesSuccessAndReturnsIt) { EXPECT_EQ(VK_CHECK(returns(VK_SUCCESS)), VK_SUCCESS); }

TEST(VkCheck, AcceptsTheCodesStatedAtTheCallSite) {
  EXPECT_EQ(VK_CHECK(returns(VK_SUBOPTIMAL_KHR), VK_SUBOPTIMAL_KHR, VK_ERROR_OUT_OF_DATE_KHR), VK_SUBOPTIMAL_KHR);
  EXPECT_EQ(VK_CHECK(returns(VK_ERROR_OUT_OF_DATE_KHR), VK_SUBOPTIMAL_KHR, VK_ERROR_OUT_OF_DATE_KHR),
            VK_ERROR_OUT_OF_DATE_KHR);
}

TEST(VkCheck, ThrowsWithCallResultFileAndLine) {
  const int line = __LINE__ + 2;
  try {
    VK_CHECK(returns(VK_ERROR_DEVICE_LOST));
    FAIL() << "VK_CHECK did not throw";
  } catch (const VulkanError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.result(), VK_ERROR_DEVICE_LOST);
    EXPECT_NE(what.find("returns(VK_ERROR_DEVICE_LOST)"), std::string::npos) << what;
    EXPECT_NE(what.find("returned VK_ERROR_DEVICE_LOST"), std::string::npos) << what;
    EXPECT_NE(what.find("check_test.cpp:" + std::to_string(line)), std::string::npos) << what;
  }
}

TEST(VkCheck, SuboptimalIsAnErrorUnlessAccepted) {
  EXPECT_THROW(VK_CHECK(returns(VK_SUBOPTIMAL_KHR)), VulkanError);
  EXPECT_THROW(VK_CHECK(returns(VK_TIMEOUT), VK_NOT_READY), VulkanError);
}
