#include "descriptors.hpp"

#include "check.hpp"

namespace vkt {

//> descriptor-impl
DescriptorSetLayout createSetLayout(VkDevice device, const std::vector<VkDescriptorSetLayoutBinding>& bindings) {
    const VkDescriptorSetLayoutCreateInfo info{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO,
                                               .bindingCount = static_cast<uint32_t>(bindings.size()),
                                               .pBindings = bindings.data()};
    DescriptorSetLayout layout(device);
    VK_CHECK(vkCreateDescriptorSetLayout(device, &info, nullptr, &layout.handle));
    return layout;
}

DescriptorPool createPoolFor(VkDevice device, const std::vector<VkDescriptorSetLayoutBinding>& bindings,
                             uint32_t sets) {
    std::vector<VkDescriptorPoolSize> sizes;
    for (const auto& b : bindings) sizes.push_back({b.descriptorType, b.descriptorCount * sets});
    const VkDescriptorPoolCreateInfo info{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO,
                                          .maxSets = sets,
                                          .poolSizeCount = static_cast<uint32_t>(sizes.size()),
                                          .pPoolSizes = sizes.data()};
    DescriptorPool pool(device);
    VK_CHECK(vkCreateDescriptorPool(device, &info, nullptr, &pool.handle));
    return pool;
}

std::vector<VkDescriptorSet> allocateSets(VkDevice device, VkDescriptorPool pool, VkDescriptorSetLayout layout,
                                          uint32_t count) {
    const std::vector<VkDescriptorSetLayout> layouts(count, layout);
    const VkDescriptorSetAllocateInfo info{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO,
                                           .descriptorPool = pool,
                                           .descriptorSetCount = count,
                                           .pSetLayouts = layouts.data()};
    std::vector<VkDescriptorSet> sets(count);
    VK_CHECK(vkAllocateDescriptorSets(device, &info, sets.data()));
    return sets;
}

//< descriptor-impl

} // namespace vkt
