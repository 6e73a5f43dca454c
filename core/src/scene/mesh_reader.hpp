#pragma once
// The mesh reader process's loop, for scene/mesh.cpp and the fuzz build's uninstrumented
// reader (fuzz/mesh_reader.cpp). Internal: not installed.

namespace graspling::scene::detail {

/// Answers each path sent on the socket `fd` (u64 length, bytes) with what assimp reads from
/// that file (u64 length, bytes: a mesh or a MeshError's problem), until the socket closes;
/// then exits the process. A crash here is the process's alone: default signal actions, no
/// core file, nothing printed.
[[noreturn]] void serve_mesh_reader(int fd);

}  // namespace graspling::scene::detail
