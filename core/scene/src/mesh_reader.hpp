#pragma once
// The mesh reader process's loop, for scene/mesh.cpp and the fuzz build's uninstrumented
// reader (fuzz/mesh_reader.cpp). Internal: not installed.

// 1 where the reader process reads each file under an address-space limit (RLIMIT_AS), else 0:
// no limit off Unix (no reader process) or under a sanitizer that reserves terabytes of shadow
// address space (ASan, TSan, MSan). tests/core/scene/test_mesh.cpp reads it too.
#if !(defined(__unix__) || defined(__APPLE__))
#define GRASPLING_MESH_READER_MEMORY_LIMIT 0
#elif defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define GRASPLING_MESH_READER_MEMORY_LIMIT 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || \
    __has_feature(memory_sanitizer)
#define GRASPLING_MESH_READER_MEMORY_LIMIT 0
#endif
#endif
#ifndef GRASPLING_MESH_READER_MEMORY_LIMIT
#define GRASPLING_MESH_READER_MEMORY_LIMIT 1
#endif

namespace graspling::scene::detail {

/// Answers each path sent on the socket `fd` (u64 length, bytes) with what assimp reads from
/// that file (u64 length, bytes: a mesh or a MeshError's problem), until the socket closes;
/// then exits the process. A crash here is the process's alone: default signal actions, no
/// core file, nothing printed.
[[noreturn]] void serve_mesh_reader(int fd);

}  // namespace graspling::scene::detail
