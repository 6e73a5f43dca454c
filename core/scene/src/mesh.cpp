#include "graspling/scene/mesh.hpp"

#include "mesh_reader.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/IOStream.hpp>
#include <assimp/IOSystem.hpp>
#include <assimp/Importer.hpp>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <mutex>
#include <new>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <unordered_map>

#if defined(__unix__) || defined(__APPLE__)
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#define GRASPLING_MESH_READER_PROCESS 1
// In a sanitizer build, the sanitizer's (and libFuzzer's) handler of a fatal error; the reader
// process clears it, so that assimp failing there is the reader's death alone.
extern "C" void __sanitizer_set_death_callback(void (*callback)(void)) __attribute__((weak));
#endif

namespace graspling::scene {

using physics::TriangleMesh;
using physics::Vec3;

namespace {

// What a file's reader may do: 16 reads or seeks per byte of the files it opened and 100,000
// more, and read 64 times their bytes and 1 MiB more. A reader caught in a loop by a malformed
// file (assimp 5.2.5's PLY reader seeks forever on some) runs out and fails instead of hanging
// the process; one reading byte by byte, or each file a few times over, does not.
struct ReadBudget {
  std::uint64_t operations = 100'000, bytes = std::uint64_t(1) << 20;
  void grant(std::uint64_t file_bytes) {
    operations += 16 * file_bytes;
    bytes += 64 * file_bytes;
  }
  void spend(std::uint64_t read) {
    if (operations == 0 || read > bytes)
      throw std::runtime_error(
          "its reader went on reading far longer than the file warrants (a loop on malformed "
          "content)");
    --operations;
    bytes -= read;
  }
};

// A file in memory, read through the budget.
class BudgetStream : public Assimp::IOStream {
 public:
  BudgetStream(std::string data, ReadBudget& budget) : data_(std::move(data)), budget_(budget) {}
  size_t Read(void* out, size_t size, size_t count) override {
    const size_t n = size == 0 ? 0 : std::min(count, (data_.size() - pos_) / size);
    budget_.spend(n * size);
    if (n > 0) std::memcpy(out, data_.data() + pos_, n * size);
    pos_ += n * size;
    return n;
  }
  size_t Write(const void*, size_t, size_t) override { return 0; }
  aiReturn Seek(size_t offset, aiOrigin origin) override {
    budget_.spend(0);
    const size_t base = origin == aiOrigin_CUR ? pos_ : origin == aiOrigin_END ? data_.size() : 0;
    const size_t to = base + offset;  // wraps as fseek's long offset does for a negative one
    if (to > data_.size()) return aiReturn_FAILURE;
    pos_ = to;
    return aiReturn_SUCCESS;
  }
  size_t Tell() const override { return pos_; }
  size_t FileSize() const override { return data_.size(); }
  void Flush() override {}

 private:
  std::string data_;
  size_t pos_ = 0;
  ReadBudget& budget_;
};

// The reader process's memory: while it reads a file its address space may grow by 256 MiB
// and 64 times the bytes of every file it opens (the mesh, and an OBJ's materials or a glTF's
// buffers). A count in a malformed file otherwise has assimp allocate and fill what it says
// before anything checks it: a 188-byte PLY file whose face claims 927,050,983 corners took
// 14.5 GB and 32 s before assimp refused it, another 16.5 GB and over 100 s (fuzz findings).
// Past the limit an allocation fails at once and the file is a MeshError. Only in the reader
// process (in this one the limit would bind everything else), and not under a sanitizer.
[[maybe_unused]] constexpr std::uint64_t kReaderMemoryBase = std::uint64_t(256) << 20;  // bytes
constexpr std::uint64_t kReaderMemoryPerByte = 64;

struct MemoryLimit {
  bool active = false;
  std::uint64_t mapped = 0;     // bytes mapped when the file's reading began
  std::uint64_t allowance = 0;  // bytes it may add
};
MemoryLimit memory_limit;  // the reader process has one thread

#ifdef GRASPLING_MESH_READER_PROCESS
bool apply_memory_limit() {
  rlimit lim{};
  if (::getrlimit(RLIMIT_AS, &lim) != 0) return false;
  const std::uint64_t want = memory_limit.mapped + memory_limit.allowance;
  if (lim.rlim_max != RLIM_INFINITY && want > lim.rlim_max) return false;
  lim.rlim_cur = rlim_t(want);
  return ::setrlimit(RLIMIT_AS, &lim) == 0;
}
#endif

// Starts the limit for one file: what the process maps now and kReaderMemoryBase. Nothing
// when no limit can be set (a sanitizer build, no /proc, a hard limit already lower).
void limit_memory() {
#if GRASPLING_MESH_READER_MEMORY_LIMIT
  long pages = 0;
  if (std::FILE* f = std::fopen("/proc/self/statm", "r")) {
    if (std::fscanf(f, "%ld", &pages) != 1) pages = 0;
    std::fclose(f);
  }
  const long page = ::sysconf(_SC_PAGESIZE);
  if (pages <= 0 || page <= 0) return;
  memory_limit.mapped = std::uint64_t(pages) * std::uint64_t(page);
  memory_limit.allowance = kReaderMemoryBase;
  memory_limit.active = apply_memory_limit();
#endif
}

// Widens the limit, when one is set, by what a file of `bytes` may need.
void grant_memory([[maybe_unused]] std::uint64_t bytes) {
#ifdef GRASPLING_MESH_READER_PROCESS
  if (!memory_limit.active) return;
  memory_limit.allowance +=
      kReaderMemoryPerByte * std::min<std::uint64_t>(bytes, std::uint64_t(1) << 40);
  memory_limit.active = apply_memory_limit();
#endif
}

// Lifts the limit; the allowance it had (bytes), or 0 when none was set.
std::uint64_t unlimit_memory() {
  if (!memory_limit.active) return 0;
  memory_limit.active = false;
#ifdef GRASPLING_MESH_READER_PROCESS
  rlimit lim{};
  if (::getrlimit(RLIMIT_AS, &lim) == 0) {
    lim.rlim_cur = lim.rlim_max;
    ::setrlimit(RLIMIT_AS, &lim);
  }
#endif
  return memory_limit.allowance;
}

// assimp opens the mesh file and any it names (an OBJ's materials, a glTF's buffers) through
// this: regular files only, read whole into memory, every read and seek on the budget.
class BudgetIO : public Assimp::IOSystem {
 public:
  bool Exists(const char* file) const override {
    std::error_code ec;
    return std::filesystem::is_regular_file(file, ec);
  }
  char getOsSeparator() const override { return '/'; }
  Assimp::IOStream* Open(const char* file, const char* mode) override {
    if (!Exists(file) || std::strchr(mode, 'w') || std::strchr(mode, 'a')) return nullptr;
    std::error_code ec;
    grant_memory(std::filesystem::file_size(file, ec));  // before its bytes are read in
    std::ifstream in(file, std::ios::binary);
    if (!in) return nullptr;
    std::string data{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    if (in.bad()) return nullptr;
    budget_.grant(data.size());
    return new BudgetStream(std::move(data), budget_);
  }
  void Close(Assimp::IOStream* file) override { delete file; }

 private:
  ReadBudget budget_;
};

// Deeper node trees than this are refused rather than recursed into.
constexpr int kMaxNodeDepth = 256;

void collect(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent, TriangleMesh& out,
             const std::filesystem::path& path, int depth = 0) {
  if (depth > kMaxNodeDepth)
    throw MeshError(path, "nests its nodes deeper than " + std::to_string(kMaxNodeDepth));
  const aiMatrix4x4 m = parent * node->mTransformation;
  for (unsigned k = 0; k < node->mNumMeshes; ++k) {
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[k]];
    const int base = int(out.vertices.size());
    for (unsigned i = 0; i < mesh->mNumVertices; ++i) {
      const aiVector3D p = m * mesh->mVertices[i];
      out.vertices.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no surface
      out.triangles.push_back({base + int(face.mIndices[0]), base + int(face.mIndices[1]),
                               base + int(face.mIndices[2])});
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c)
    collect(scene, node->mChildren[c], m, out, path, depth + 1);
}

// The most corners a face may have: assimp's triangulation of a polygon takes time that grows
// steeply with its corners, worst when they repeat (a fuzz finding: a PLY face of 9,334
// corners over 43 vertices took 16.8 s). Reading a file of one convex 1,024-gon takes 24 ms,
// 18 ms of it the triangulation; one of a 4,096-gon 0.25 s, 0.24 s of it the triangulation.
constexpr unsigned kMaxFaceCorners = 1024;

// Empty when every mesh of the scene is made of faces of 1 to kMaxFaceCorners corners, each a
// vertex of the mesh, and announces polygons (faces of more than 3 corners) only when it has
// one.
std::string structure_problem(const aiScene& scene) {
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh* mesh = scene.mMeshes[m];
    const std::string which = "mesh " + std::to_string(m);
    if (!mesh || (mesh->mNumVertices > 0 && !mesh->mVertices) ||
        (mesh->mNumFaces > 0 && !mesh->mFaces))
      return which + " is malformed (no vertex or face storage)";
    unsigned most = 0;
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices == 0 || !face.mIndices)
        return which + " has a face without corners (face " + std::to_string(f) + ")";
      if (face.mNumIndices > kMaxFaceCorners)
        return which + " has a face of " + std::to_string(face.mNumIndices) + " corners (face " +
               std::to_string(f) + "); at most " + std::to_string(kMaxFaceCorners) +
               " are read, as triangulating a larger polygon can take minutes";
      for (unsigned k = 0; k < face.mNumIndices; ++k)
        if (face.mIndices[k] >= mesh->mNumVertices)
          return which + " has a face corner that is no vertex (face " + std::to_string(f) + ")";
      most = std::max(most, face.mNumIndices);
    }
    if ((mesh->mPrimitiveTypes & aiPrimitiveType_POLYGON) && most <= 3)
      return which + " announces polygons and has none";
  }
  return {};
}

struct KeyHash {
  std::size_t operator()(const std::array<long long, 3>& k) const noexcept {
    return std::size_t(k[0] * 73856093LL ^ k[1] * 19349663LL ^ k[2] * 83492791LL);
  }
};

}  // namespace

TriangleMesh weld_vertices(const TriangleMesh& mesh, double tolerance) {
  TriangleMesh out;
  std::unordered_map<std::array<long long, 3>, std::vector<int>, KeyHash> cells;
  std::vector<int> remap(mesh.vertices.size());
  const double cell = tolerance > 0 ? tolerance : 1e-12;
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Vec3& p = mesh.vertices[i];
    const std::array<long long, 3> key{(long long)std::floor(p.x() / cell),
                                       (long long)std::floor(p.y() / cell),
                                       (long long)std::floor(p.z() / cell)};
    int found = -1;
    for (int dx = -1; dx <= 1 && found < 0; ++dx)
      for (int dy = -1; dy <= 1 && found < 0; ++dy)
        for (int dz = -1; dz <= 1 && found < 0; ++dz) {
          auto it = cells.find({key[0] + dx, key[1] + dy, key[2] + dz});
          if (it == cells.end()) continue;
          for (int j : it->second)
            if ((out.vertices[j] - p).norm() <= tolerance) {
              found = j;
              break;
            }
        }
    if (found < 0) {
      found = int(out.vertices.size());
      out.vertices.push_back(p);
      cells[key].push_back(found);
    }
    remap[i] = found;
  }
  for (const auto& t : mesh.triangles) {
    const std::array<int, 3> r{remap[t[0]], remap[t[1]], remap[t[2]]};
    if (r[0] == r[1] || r[1] == r[2] || r[0] == r[2]) continue;
    out.triangles.push_back(r);
  }
  return out;
}

std::string closed_mesh_problem(const TriangleMesh& mesh) {
  std::map<std::pair<int, int>, int> edges;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      ++edges[{std::min(a, b), std::max(a, b)}];
    }
  int bad = 0;
  std::pair<int, int> first{-1, -1};
  int first_count = 0;
  for (const auto& [e, n] : edges)
    if (n != 2) {
      if (bad++ == 0) {
        first = e;
        first_count = n;
      }
    }
  if (bad == 0) return {};
  std::ostringstream s;
  s << "not closed: " << bad << " of " << edges.size()
    << " edges are not shared by exactly two triangles (edge between vertices " << first.first
    << " and " << first.second << " has " << first_count << ")";
  return s.str();
}

double signed_volume(const TriangleMesh& mesh) {
  double v = 0;
  for (const auto& t : mesh.triangles)
    v += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]]));
  return v / 6.0;
}

namespace {

// Every triangle of every mesh in the file's scene, node transforms applied, in file units, as
// assimp reads it. MeshError when it does not load.
TriangleMesh read_with_assimp(const std::filesystem::path& path) {
  // One importer per thread, reused: making one makes every reader and processing step.
  thread_local Assimp::Importer importer;
  struct FreeScene {
    Assimp::Importer& i;
    ~FreeScene() { i.FreeScene(); }
  } free_scene{importer};
  importer.SetIOHandler(new BudgetIO);  // the importer owns it (and deletes the last one)
  // What the file's reader made is checked before any processing step runs on it: assimp's
  // own check (aiProcess_ValidateDataStructure), then ours for what it lets through and its
  // triangulation asserts on (aborting the process): a face without corners, polygons
  // announced that are not there.
  const aiScene* scene = nullptr;
  try {
    scene = importer.ReadFile(path.string(), aiProcess_ValidateDataStructure);
  } catch (const std::exception& e) {  // thrown where assimp does not catch (format detection)
    throw MeshError(path, std::string("does not load: ") + e.what());
  }
  if (!scene || !scene->mRootNode) {
    // assimp catches what its reader throws, std::bad_alloc too, and keeps its what()
    if (std::string(importer.GetErrorString()) == std::bad_alloc().what()) throw std::bad_alloc();
    throw MeshError(path, std::string("does not load: ") + importer.GetErrorString());
  }
  if (const std::string p = structure_problem(*scene); !p.empty()) throw MeshError(path, p);
  scene = importer.ApplyPostProcessing(aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  if (!scene || !scene->mRootNode)
    throw MeshError(path, std::string("does not load: ") + importer.GetErrorString());
  TriangleMesh raw;
  collect(scene, scene->mRootNode, aiMatrix4x4(), raw, path);
  return raw;
}

// read_with_assimp in this process: running out of memory is a MeshError too.
TriangleMesh read_here(const std::filesystem::path& path) {
  try {
    return read_with_assimp(path);
  } catch (const std::bad_alloc&) {
    throw MeshError(path, "does not load: reading it ran out of memory");
  }
}

#ifdef GRASPLING_MESH_READER_PROCESS

// What read_with_assimp gives, as bytes: 'M', the vertex and triangle counts (u64) and their
// values (f64, i32); or 'E' and the MeshError's problem. Under the reader's memory limit.
std::string answer_for(const std::filesystem::path& path) {
  std::string a;
  auto put = [&](const void* p, std::size_t n) { a.append(static_cast<const char*>(p), n); };
  limit_memory();
  try {
    const TriangleMesh raw = read_with_assimp(path);
    const std::uint64_t counts[2] = {raw.vertices.size(), raw.triangles.size()};
    a = "M";
    put(counts, sizeof counts);
    for (const Vec3& v : raw.vertices) {
      const double xyz[3] = {v.x(), v.y(), v.z()};
      put(xyz, sizeof xyz);
    }
    for (const auto& t : raw.triangles) put(t.data(), sizeof(int) * 3);
  } catch (const MeshError& e) {
    a = "E" + e.problem();
  } catch (const std::bad_alloc&) {
    const std::uint64_t allowance = unlimit_memory();
    a = allowance > 0 ? "Edoes not load: reading it took more than its memory allowance of " +
                            std::to_string(allowance >> 20) +
                            " MiB (256 MiB and 64 times the size of the files it read; a count "
                            "in the file far too large?)"
                      : "Edoes not load: reading it ran out of memory";
  } catch (...) {
    a = "Edoes not load: the mesh reader failed";
  }
  return a;
}

// The answer's mesh; MeshError for an 'E' answer or a malformed one.
TriangleMesh mesh_of_answer(const std::filesystem::path& path, const std::string& a) {
  if (!a.empty() && a[0] == 'E') throw MeshError(path, a.substr(1));
  const auto malformed = [&] {
    return MeshError(path, "does not load: the mesh reader's answer is malformed");
  };
  std::uint64_t counts[2];
  if (a.empty() || a[0] != 'M' || a.size() < 1 + sizeof counts) throw malformed();
  std::memcpy(counts, a.data() + 1, sizeof counts);
  const std::uint64_t nv = counts[0], nt = counts[1];
  if (nv > a.size() / 24 || nt > a.size() / 12 || a.size() != 1 + sizeof counts + 24 * nv + 12 * nt)
    throw malformed();
  TriangleMesh raw;
  const char* p = a.data() + 1 + sizeof counts;
  raw.vertices.resize(nv);
  for (auto& v : raw.vertices) {
    double xyz[3];
    std::memcpy(xyz, p, sizeof xyz);
    p += sizeof xyz;
    v = Vec3(xyz[0], xyz[1], xyz[2]);
  }
  raw.triangles.resize(nt);
  for (auto& t : raw.triangles) {
    std::memcpy(t.data(), p, sizeof(int) * 3);
    p += sizeof(int) * 3;
    for (int k : t)
      if (k < 0 || std::uint64_t(k) >= nv) throw malformed();
  }
  return raw;
}

bool send_all(int fd, const void* data, std::size_t n) {
  const char* p = static_cast<const char*>(data);
  while (n > 0) {
    const ssize_t w = ::send(fd, p, n, MSG_NOSIGNAL);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    p += w;
    n -= std::size_t(w);
  }
  return true;
}

bool recv_all(int fd, void* data, std::size_t n) {
  char* p = static_cast<char*>(data);
  while (n > 0) {
    const ssize_t r = ::recv(fd, p, n, 0);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return false;
    p += r;
    n -= std::size_t(r);
  }
  return true;
}

}  // namespace

[[noreturn]] void detail::serve_mesh_reader(int fd) {
  // A crash is this process's alone: default actions, no core file, no sanitizer callback,
  // nothing printed.
  for (int sig : {SIGSEGV, SIGBUS, SIGABRT, SIGILL, SIGFPE, SIGTRAP}) ::signal(sig, SIG_DFL);
  sigset_t none;
  sigemptyset(&none);
  ::sigprocmask(SIG_SETMASK, &none, nullptr);
  const rlimit no_core{0, 0};
  ::setrlimit(RLIMIT_CORE, &no_core);
  if (__sanitizer_set_death_callback) __sanitizer_set_death_callback(nullptr);
  if (const int null = ::open("/dev/null", O_WRONLY); null >= 0) {
    ::dup2(null, 1);
    ::dup2(null, 2);
  }
  for (;;) {
    std::uint64_t n = 0;
    if (!recv_all(fd, &n, sizeof n) || n > (std::uint64_t(1) << 20)) ::_exit(0);
    std::string path(n, '\0');
    if (!recv_all(fd, path.data(), n)) ::_exit(0);
    const std::string a = answer_for(path);
    unlimit_memory();
    const std::uint64_t len = a.size();
    if (!send_all(fd, &len, sizeof len) || !send_all(fd, a.data(), a.size())) ::_exit(0);
  }
}

namespace {

#ifdef GRASPLING_FUZZ_MESH_READER
// In a fuzz build the forked reader becomes fuzz_mesh_reader (fuzz/mesh_reader.cpp), this
// reader built without sanitizers or coverage: a crash in the reader is a MeshError, never a
// finding, so instrumenting it finds nothing, and under AddressSanitizer every large buffer
// assimp allocates is a fresh mapping (16 MiB for each OBJ file), which made the mesh fuzzer
// run at 20-55 inputs per second. Only async-signal-safe calls between the fork and the exec.
// Returns (to read in this process after all) when it cannot be run, saying so on stderr.
void exec_uninstrumented_reader(int fd, const std::string& fd_arg) {
  const int flags = ::fcntl(fd, F_GETFD);
  if (flags >= 0 && ::fcntl(fd, F_SETFD, flags & ~FD_CLOEXEC) == 0) {
    char* const argv[] = {const_cast<char*>(GRASPLING_FUZZ_MESH_READER),
                          const_cast<char*>(fd_arg.c_str()), nullptr};
    ::execv(GRASPLING_FUZZ_MESH_READER, argv);
  }
  static const char msg[] = "mesh reader: cannot run " GRASPLING_FUZZ_MESH_READER
                            "; reading in the instrumented "
                            "process (slower)\n";
  [[maybe_unused]] const ssize_t w = ::write(2, msg, sizeof msg - 1);
}
#endif

// A reader process and the socket to it.
class Reader {
 public:
  /// s for one file's answer: generous for any mesh a target would be made of.
  static constexpr int kAnswerSeconds = 120;
  // Forks the reader; false when no process can be made.
  bool start() {
    int sv[2];
    if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0) return false;
#ifdef GRASPLING_FUZZ_MESH_READER
    const std::string fd_arg = std::to_string(sv[1]);  // made before the fork: no allocation after
#endif
    const pid_t pid = ::fork();
    if (pid < 0) {
      ::close(sv[0]);
      ::close(sv[1]);
      return false;
    }
    if (pid == 0) {
      ::close(sv[0]);
#ifdef GRASPLING_FUZZ_MESH_READER
      exec_uninstrumented_reader(sv[1], fd_arg);
#endif
      detail::serve_mesh_reader(sv[1]);
    }
    ::close(sv[1]);
    pid_ = pid;
    fd_ = sv[0];
    // The reader answers within kAnswerSeconds or is killed: it is forked from a process that
    // may have other threads, and a lock one of them held at the fork stays held in the child.
    const timeval limit{kAnswerSeconds, 0};
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &limit, sizeof limit);
    return true;
  }
  bool running() const {
    return pid_ > 0;
  }
  // The answer for `path`; MeshError naming how the reader died when it did (it is then
  // stopped).
  std::string ask(const std::filesystem::path& path) {
    const std::string p = path.string();
    const std::uint64_t n = p.size();
    std::uint64_t len = 0;
    std::string a;
    if (send_all(fd_, &n, sizeof n) && send_all(fd_, p.data(), p.size()) &&
        recv_all(fd_, &len, sizeof len) && len <= (std::uint64_t(1) << 40)) {
      a.resize(len);
      if (recv_all(fd_, a.data(), len)) return a;
    }
    if (errno == EAGAIN || errno == EWOULDBLOCK) {
      ::kill(pid_, SIGKILL);
      stop();
      throw MeshError(path, "does not load: the mesh reader (assimp) gave no answer in " +
                                std::to_string(kAnswerSeconds) + " s");
    }
    const int status = stop();
    if (WIFSIGNALED(status))
      throw MeshError(path, "does not load: the mesh reader (assimp) crashed on it (signal " +
                                std::to_string(WTERMSIG(status)) + ")");
    throw MeshError(path, "does not load: the mesh reader (assimp) failed on it");
  }
  // Closes the socket (the reader then exits) and waits for it; its wait status.
  int stop() {
    int status = 0;
    if (fd_ >= 0) ::close(fd_);
    if (pid_ > 0)
      while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
      }
    fd_ = pid_ = -1;
    return status;
  }

 private:
  pid_t pid_ = -1;
  int fd_ = -1;
};

// read_with_assimp in a process of its own (fork), so that a file that crashes one of
// assimp's readers (assimp 5.2.5's PLY reader reads out of bounds on some) is a MeshError in
// this one; in this process when no process can be made. A fuzz build keeps one reader for
// a thousand files (a fork under AddressSanitizer costs some 25 ms, more than the read
// itself); otherwise each file has its own, gone when it is read.
TriangleMesh read_in_reader_process(const std::filesystem::path& path) {
#ifdef GRASPLING_FUZZ_BUILD
  static std::mutex mutex;
  static Reader reader;
  static int served = 0;
  std::lock_guard<std::mutex> lock(mutex);
  if (!reader.running() && !reader.start()) return read_here(path);
  const std::string a = reader.ask(path);
  if (++served % 1000 == 0) reader.stop();  // a fresh one now and then: assimp leaks
  return mesh_of_answer(path, a);
#else
  Reader reader;
  if (!reader.start()) return read_here(path);
  const std::string a = reader.ask(path);  // MeshError when it died
  reader.stop();
  return mesh_of_answer(path, a);
#endif
}

#endif

}  // namespace

TriangleMesh load_mesh(const std::filesystem::path& path, double scale) {
  if (!(scale > 0) || !std::isfinite(scale))
    throw MeshError(path, "scale must be > 0 m per unit, got " + std::to_string(scale));
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw MeshError(path, "no such file");
  if (std::filesystem::is_directory(path, ec)) throw MeshError(path, "is a directory");
#ifdef GRASPLING_MESH_READER_PROCESS
  TriangleMesh raw = read_in_reader_process(path);
#else
  TriangleMesh raw = read_here(path);
#endif
  if (raw.triangles.empty()) throw MeshError(path, "holds no triangles (empty mesh)");
  for (auto& v : raw.vertices) {
    v *= scale;
    if (!v.allFinite()) throw MeshError(path, "has a vertex that is not finite");
  }
  Vec3 lo = raw.vertices[0], hi = raw.vertices[0];
  for (const auto& v : raw.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const double size = (hi - lo).norm();
  if (!(size > 0)) throw MeshError(path, "all vertices coincide");
  TriangleMesh mesh = weld_vertices(raw, 1e-6 * size);
  if (mesh.triangles.empty()) throw MeshError(path, "every triangle is degenerate");
  if (std::string p = closed_mesh_problem(mesh); !p.empty()) throw MeshError(path, p);
  const double vol = signed_volume(mesh);
  if (std::abs(vol) <= 1e-12 * size * size * size)
    throw MeshError(path, "encloses no volume (flat)");
  if (vol < 0)
    for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
  return mesh;
}

}  // namespace graspling::scene
