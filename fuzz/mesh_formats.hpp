#pragma once
// The mesh fuzzer's formats: an input's first byte picks the file's extension (and so
// assimp's reader), kMeshExtensions[byte % kMeshFormats]; the rest is the file.

#include <cstddef>

namespace fuzz {

// OBJ, STL, PLY and glTF (the formats of data/meshes and the tests), and a few more assimp reads.
inline constexpr const char* kMeshExtensions[] = {"obj", "stl", "ply", "gltf", "glb",
                                                  "off", "dae", "3ds", "x"};
inline constexpr std::size_t kMeshFormats = sizeof kMeshExtensions / sizeof kMeshExtensions[0];

}  // namespace fuzz
