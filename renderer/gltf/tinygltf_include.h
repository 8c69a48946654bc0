#pragma once
// The one way we include tiny_gltf.h. Debian's libtinygltf is built with stb_image inside the shared
// library but ships no stb headers; the declarations below need none, and we install our own
// OpenImageIO-based image loader anyway (gltf_images.h). Never define TINYGLTF_IMPLEMENTATION here:
// the implementation lives in libtinygltf.so.
#define TINYGLTF_NO_INCLUDE_STB_IMAGE
#define TINYGLTF_NO_INCLUDE_STB_IMAGE_WRITE
#include <tiny_gltf.h>
