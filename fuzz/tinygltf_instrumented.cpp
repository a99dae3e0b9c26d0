// The fuzz build compiles tinygltf from its header instead of linking Debian's libtinygltf.so,
// so that libFuzzer's coverage and ASan/UBSan reach into tinygltf's parser too (the shared
// library is uninstrumented: the fuzzer would be blind inside it). Same header, same version
// (2.7), same defaults as the Debian build; stb_image's implementation still comes from libstb.
// The regular build never compiles this file.
#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>
