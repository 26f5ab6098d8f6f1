#include "options/names.hpp"

#include <gtest/gtest.h>

namespace toptrace::options {
namespace {

TEST(BackendNames, RoundTripAndRefuseOthers) {
  for (Backend b : kBackends) EXPECT_EQ(backend_named(backend_name(b)), b);
  EXPECT_EQ(backend_named("egl"), Backend::EGL);
  EXPECT_FALSE(backend_named("vulkan"));
  EXPECT_FALSE(backend_named("OSMesa"));  // names are exact
  EXPECT_EQ(quoted_list(kBackendNames), "\"osmesa\", \"egl\"");
}

}  // namespace
}  // namespace toptrace::options
