#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "engine/gpu/device_select.hpp"
#include "tests/support/gpu_test_context.hpp"

using namespace skinview::gpu;

namespace {

PhysicalDeviceInfo fake(uint32_t index, std::string name, VkPhysicalDeviceType type, VkDriverId driver) {
  PhysicalDeviceInfo d;
  d.index = index;
  d.name = std::move(name);
  d.type = type;
  d.driverId = driver;
  d.driverName = "fake";
  d.apiVersion = VK_API_VERSION_1_3;
  d.hasGraphicsQueue = true;
  return d;
}

std::vector<PhysicalDeviceInfo> machine() {
  return {fake(0, "NVIDIA GeForce RTX 3060", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU, VK_DRIVER_ID_NVIDIA_PROPRIETARY),
          fake(1, "Intel(R) UHD Graphics 620", VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU, VK_DRIVER_ID_INTEL_OPEN_SOURCE_MESA),
          fake(2, "llvmpipe (LLVM 15.0.6, 256 bits)", VK_PHYSICAL_DEVICE_TYPE_CPU, VK_DRIVER_ID_MESA_LLVMPIPE)};
}

}  // namespace

TEST(ChooseDevice, PrefersLavapipeForDeterministicOutput) {
  auto devices = machine();
  auto chosen = chooseDevice(devices, std::nullopt);
  ASSERT_TRUE(chosen) << chosen.error();
  EXPECT_EQ(*chosen, 2u);
}

TEST(ChooseDevice, WithoutLavapipeTakesDiscreteThenIntegratedThenCpu) {
  auto devices = machine();
  devices.pop_back();
  EXPECT_EQ(*chooseDevice(devices, std::nullopt), 0u);
  devices.erase(devices.begin());
  EXPECT_EQ(*chooseDevice(devices, std::nullopt), 1u);
  std::vector<PhysicalDeviceInfo> onlyCpu = {fake(0, "SwiftShader", VK_PHYSICAL_DEVICE_TYPE_CPU, VK_DRIVER_ID_GOOGLE_SWIFTSHADER)};
  EXPECT_EQ(*chooseDevice(onlyCpu, std::nullopt), 0u) << "CPU devices must not be skipped";
}

TEST(ChooseDevice, NeverPicksADeviceWithoutGraphicsOrBelowVulkan12) {
  auto devices = machine();
  devices[2].hasGraphicsQueue = false;
  devices[0].apiVersion = VK_API_VERSION_1_1;
  EXPECT_EQ(*chooseDevice(devices, std::nullopt), 1u);
  devices[1].hasGraphicsQueue = false;
  auto none = chooseDevice(devices, std::nullopt);
  ASSERT_FALSE(none);
  EXPECT_NE(none.error().find("no usable Vulkan device"), std::string::npos) << none.error();
}

TEST(ChooseDevice, ByIndexAndByCaseInsensitiveNameSubstring) {
  auto devices = machine();
  EXPECT_EQ(*chooseDevice(devices, std::string("1")), 1u);
  EXPECT_EQ(*chooseDevice(devices, std::string("geforce")), 0u);
  EXPECT_EQ(*chooseDevice(devices, std::string("LLVMPIPE")), 2u);
}

TEST(ChooseDevice, UnknownRequestListsTheDevices) {
  auto devices = machine();
  for (std::string request : {"7", "radeon", "99999999999999999999"}) {
    auto r = chooseDevice(devices, request);
    ASSERT_FALSE(r) << request;
    EXPECT_NE(r.error().find(request), std::string::npos) << r.error();
    EXPECT_EQ(r.errorKind(), skinview::ErrorKind::InvalidArgument);
    EXPECT_NE(r.error().find("llvmpipe"), std::string::npos) << r.error();
    EXPECT_NE(r.error().find("GeForce"), std::string::npos) << r.error();
  }
}

TEST(ChooseDevice, NoDeviceNamesThePackage) {
  auto r = chooseDevice({}, std::nullopt);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find("install mesa-vulkan-drivers"), std::string::npos) << r.error();
}

TEST(MissingFeatures, NamesEachMissingRequiredFeature) {
  VkPhysicalDeviceFeatures available{};
  available.fillModeNonSolid = VK_TRUE;
  FeatureRequirements required;
  EXPECT_TRUE(missingFeatures(available, required).empty());
  required.fillModeNonSolid = true;
  EXPECT_TRUE(missingFeatures(available, required).empty());
  required.vertexPipelineStoresAndAtomics = true;
  required.samplerAnisotropy = true;
  auto missing = missingFeatures(available, required);
  ASSERT_EQ(missing.size(), 2u);
  EXPECT_EQ(missing[0], "vertexPipelineStoresAndAtomics");
  EXPECT_EQ(missing[1], "samplerAnisotropy");
}

TEST(RealDevice, TheChosenDeviceOnThisMachineIsLavapipe) {
  SKINVIEW_REQUIRE_GPU(ctx);
  const PhysicalDeviceInfo& info = ctx->device.info();
  EXPECT_EQ(info.driverId, VK_DRIVER_ID_MESA_LLVMPIPE) << info.name;
  EXPECT_NE(info.name.find("llvmpipe"), std::string::npos);
  EXPECT_FALSE(info.driverInfo.empty());
  EXPECT_TRUE(ctx->instance.validationEnabled());
  EXPECT_GE(ctx->instance.apiVersion(), VK_API_VERSION_1_2);
}
