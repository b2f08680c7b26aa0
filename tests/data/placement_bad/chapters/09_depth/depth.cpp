// A later chapter that writes a render pass of its own.
void g() {
    vkCreateRenderPass2(0, 0, 0, 0);
}
