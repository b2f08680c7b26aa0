// Ownership that the type system proves: objects that others refer to cannot be moved away.
#include "render_app.hpp"
#include "render_pass.hpp"
#include "shader.hpp"

#include <gtest/gtest.h>

#include <type_traits>

// The frame loop refers to the device and the window's surface to the instance: a RenderApp
// that could be returned by value (or moved) would leave those references dangling whenever the
// copy was not elided. It is built in place instead.
static_assert(!std::is_move_constructible_v<vkt::RenderApp> && !std::is_copy_constructible_v<vkt::RenderApp>);
static_assert(!std::is_move_assignable_v<vkt::RenderApp> && !std::is_copy_assignable_v<vkt::RenderApp>);
static_assert(!std::is_copy_constructible_v<vkt::FrameLoop> && !std::is_move_constructible_v<vkt::FrameLoop>);

// Owners move, and never copy: one object, one owner.
static_assert(std::is_nothrow_move_constructible_v<vkt::RenderPass> && !std::is_copy_constructible_v<vkt::RenderPass>);
static_assert(std::is_nothrow_move_assignable_v<vkt::Pipeline> && !std::is_copy_assignable_v<vkt::Pipeline>);

TEST(Owner, MoveLeavesTheSourceEmpty) {
    // A made-up handle value: the moved-from owner must not destroy it, and the test never lets
    // the destination destroy it either (release through a zero device would be invalid).
    vkt::ShaderModule a(VK_NULL_HANDLE, reinterpret_cast<VkShaderModule>(uintptr_t{0x1234}));
    vkt::ShaderModule b(std::move(a));
    EXPECT_EQ(a.handle, VK_NULL_HANDLE);
    EXPECT_EQ(b.handle, reinterpret_cast<VkShaderModule>(uintptr_t{0x1234}));
    b.handle = VK_NULL_HANDLE; // nothing to destroy
}

TEST(SampleWindow, KeepsTheLastSamplesOnly) {
    vkt::SampleWindow w;
    for (size_t i = 0; i < vkt::SampleWindow::capacity + 10; ++i) w.add(static_cast<double>(i));
    EXPECT_EQ(w.values().size(), vkt::SampleWindow::capacity);
    // The ten oldest were overwritten by the ten newest.
    double minimum = w.values()[0];
    for (double v : w.values()) minimum = std::min(minimum, v);
    EXPECT_EQ(minimum, 10.0);
}
