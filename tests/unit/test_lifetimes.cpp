// Ownership that the type system proves: objects that others refer to cannot be moved away.
#include "memory.hpp"
#include "render_app.hpp"
#include "render_pass.hpp"
#include "sample_stats.hpp"
#include "shader.hpp"

#include <gtest/gtest.h>

#include <string>
#include <type_traits>
#include <vector>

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

// What an owner that holds owners destroys, in order, with made-up handles and a recording destroy.
namespace {
std::vector<std::string> destroyed;
void recordImage(VkDevice, VkImage h, const VkAllocationCallbacks*) {
    destroyed.push_back("image " + std::to_string(reinterpret_cast<uintptr_t>(h)));
}
void recordView(VkDevice, VkImageView h, const VkAllocationCallbacks*) {
    destroyed.push_back("view " + std::to_string(reinterpret_cast<uintptr_t>(h)));
}
struct ImageWithView : vkt::DeviceObject<VkImage, recordImage> {
    ImageWithView(uintptr_t image, uintptr_t imageView)
        : Owner(VK_NULL_HANDLE, reinterpret_cast<VkImage>(image)),
          view(VK_NULL_HANDLE, reinterpret_cast<VkImageView>(imageView)) {}
    ImageWithView(ImageWithView&&) noexcept = default;
    ImageWithView& operator=(ImageWithView&& other) noexcept { return vkt::replaceOwner(*this, std::move(other)); }
    vkt::DeviceObject<VkImageView, recordView> view;
};
} // namespace

TEST(Owner, ReplacingDestroysTheMembersBeforeTheHandle) {
    destroyed.clear();
    {
        ImageWithView a(1, 2);
        a = ImageWithView(3, 4);
        // The old view before the old image, as the destructor orders them; nothing of the new.
        EXPECT_EQ(destroyed, (std::vector<std::string>{"view 2", "image 1"}));
        EXPECT_EQ(a.handle, reinterpret_cast<VkImage>(uintptr_t{3}));
        ImageWithView& same = a;
        a = std::move(same); // self-assignment keeps what it holds
        EXPECT_EQ(destroyed.size(), 2u);
    }
    EXPECT_EQ(destroyed, (std::vector<std::string>{"view 2", "image 1", "view 4", "image 3"}));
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
