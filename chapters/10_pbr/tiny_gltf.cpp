// tinygltf's implementation, compiled here rather than taken from Debian's libtinygltf.so: that
// build decodes images with the whole of stb_image (HDR, PSD, PIC, GIF included). Here images go
// through chapter 08's restricted decoder instead (gltf.cpp installs it as the image loader);
// TINYGLTF_NO_STB_IMAGE and TINYGLTF_NO_STB_IMAGE_WRITE are set for every file of the target.
#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>
