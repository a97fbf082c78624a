#include "hipan/rl/distributed.h"

#include <fmt/format.h>

#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <cstdlib>
#include <mutex>

#include "hipan/core/error.h"

#ifdef USE_C10D_GLOO
#include <torch/csrc/distributed/c10d/ProcessGroupGloo.hpp>
#include <torch/csrc/distributed/c10d/TCPStore.hpp>
#include <torch/torch.h>
#endif

namespace hipan {

namespace {

// an integer launch variable, or `fallback` when it is unset
long env_int(const char* name, long fallback, long lowest, const char* expected) {
  const char* v = std::getenv(name);
  if (v == nullptr || *v == '\0') return fallback;
  char* end = nullptr;
  errno = 0;
  const long x = std::strtol(v, &end, 10);
  if (errno != 0 || end == v || *end != '\0' || x < lowest) {
    throw UsageError(fmt::format("environment variable {}='{}': expected {}", name, v, expected));
  }
  return x;
}

}  // namespace

LaunchEnv LaunchEnv::from_environment() {
  LaunchEnv e;
  e.world_size = static_cast<int>(env_int("WORLD_SIZE", 1, 1, "the number of ranks, an integer >= 1"));
  e.rank = static_cast<int>(env_int("RANK", 0, 0, "this process's rank, an integer in [0, WORLD_SIZE)"));
  e.local_rank = static_cast<int>(env_int("LOCAL_RANK", e.rank, 0, "the rank on this machine, an integer >= 0"));
  e.master_port = static_cast<int>(env_int("MASTER_PORT", e.master_port, 1, "rank 0's store port, 1-65535"));
  if (e.master_port > 65535) throw UsageError(fmt::format("environment variable MASTER_PORT={}: expected 1-65535", e.master_port));
  if (const char* a = std::getenv("MASTER_ADDR"); a != nullptr && *a != '\0') e.master_addr = a;
  if (const char* t = std::getenv("HIPAN_DIST_TIMEOUT"); t != nullptr && *t != '\0') {
    char* end = nullptr;
    e.timeout_s = std::strtod(t, &end);
    if (end == t || *end != '\0' || !(e.timeout_s > 0)) {
      throw UsageError(fmt::format("environment variable HIPAN_DIST_TIMEOUT='{}': expected seconds > 0", t));
    }
  }
  if (e.rank >= e.world_size) {
    throw UsageError(fmt::format("environment variable RANK={}: expected a rank in [0, WORLD_SIZE={})", e.rank,
                                 e.world_size));
  }
  return e;
}

int free_loopback_port() {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) throw Error(fmt::format("no socket for a free port ({})", std::strerror(errno)));
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof a;
  if (bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
      getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) != 0) {
    const std::string why = std::strerror(errno);
    close(fd);
    throw Error(fmt::format("no free port on 127.0.0.1 ({})", why));
  }
  close(fd);
  return ntohs(a.sin_port);
}

std::string rank_prefix(const ProcessGroup* group) {
  return group == nullptr ? "" : fmt::format("rank {} of {}: ", group->rank(), group->size());
}

#ifdef USE_C10D_GLOO

bool distributed_available() { return true; }

struct ProcessGroup::Impl {
  c10::intrusive_ptr<c10d::TCPStore> store;
  c10::intrusive_ptr<c10d::ProcessGroupGloo> group;
};

namespace {

std::chrono::milliseconds timeout_of(const LaunchEnv& e) {
  return std::chrono::milliseconds(static_cast<int64_t>(e.timeout_s * 1000));
}

// runs one collective, turning the backend's failure (a peer's closed connection, the timeout)
// into a message that says what happened
template <class F>
void guarded(const LaunchEnv& e, const char* what, F&& f) {
  try {
    f();
  } catch (const std::exception& ex) {
    std::string reason = ex.what();
    if (const auto nl = reason.find('\n'); nl != std::string::npos) reason.resize(nl);
    throw Error(fmt::format("rank {} of {}: {} failed: another rank stopped, or did not answer within "
                            "HIPAN_DIST_TIMEOUT={} s ({})",
                            e.rank, e.world_size, what, e.timeout_s, reason));
  }
}

void run(const LaunchEnv& e, const char* what, const c10::intrusive_ptr<c10d::Work>& work) {
  guarded(e, what, [&] { work->wait(timeout_of(e)); });
}

}  // namespace

ProcessGroup::ProcessGroup(const LaunchEnv& env) : env_(env), impl_(std::make_unique<Impl>()) {
  guarded(env_, fmt::format("the rendezvous at {}:{}", env_.master_addr, env_.master_port).c_str(), [&] {
    c10d::TCPStoreOptions o;
    o.port = static_cast<uint16_t>(env_.master_port);
    o.isServer = env_.rank == 0;
    o.numWorkers = env_.world_size;
    o.waitWorkers = true;
    o.timeout = timeout_of(env_);
    impl_->store = c10::make_intrusive<c10d::TCPStore>(env_.master_addr, o);
    auto options = c10d::ProcessGroupGloo::Options::create();
    options->timeout = timeout_of(env_);
    // the device torch picks: GLOO_SOCKET_IFNAME's interface, else loopback for a local run, else
    // this machine's hostname
    if (const char* ifname = std::getenv("GLOO_SOCKET_IFNAME"); ifname != nullptr && *ifname != '\0') {
      options->devices.push_back(c10d::ProcessGroupGloo::createDeviceForInterface(ifname));
    } else if (env_.master_addr == "127.0.0.1" || env_.master_addr == "localhost") {
      options->devices.push_back(c10d::ProcessGroupGloo::createDeviceForHostname("127.0.0.1"));
    } else {
      options->devices.push_back(c10d::ProcessGroupGloo::createDefaultDevice());
    }
    impl_->group = c10::make_intrusive<c10d::ProcessGroupGloo>(impl_->store, env_.rank, env_.world_size, options);
  });
}

ProcessGroup::~ProcessGroup() = default;

void ProcessGroup::all_reduce_sum(float* data, size_t n) {
  std::vector<at::Tensor> t{torch::from_blob(data, {static_cast<int64_t>(n)}, torch::kFloat32)};
  run(env_, "all-reduce", impl_->group->allreduce(t));
}

void ProcessGroup::all_reduce_sum(double* data, size_t n) {
  std::vector<at::Tensor> t{torch::from_blob(data, {static_cast<int64_t>(n)}, torch::kFloat64)};
  run(env_, "all-reduce", impl_->group->allreduce(t));
}

void ProcessGroup::all_reduce_max(double* data, size_t n) {
  std::vector<at::Tensor> t{torch::from_blob(data, {static_cast<int64_t>(n)}, torch::kFloat64)};
  c10d::AllreduceOptions o;
  o.reduceOp = c10d::ReduceOp::MAX;
  run(env_, "all-reduce", impl_->group->allreduce(t, o));
}

void ProcessGroup::broadcast(float* data, size_t n, int root) {
  std::vector<at::Tensor> t{torch::from_blob(data, {static_cast<int64_t>(n)}, torch::kFloat32)};
  c10d::BroadcastOptions o;
  o.rootRank = root;
  run(env_, "broadcast", impl_->group->broadcast(t, o));
}

void ProcessGroup::broadcast(double* data, size_t n, int root) {
  std::vector<at::Tensor> t{torch::from_blob(data, {static_cast<int64_t>(n)}, torch::kFloat64)};
  c10d::BroadcastOptions o;
  o.rootRank = root;
  run(env_, "broadcast", impl_->group->broadcast(t, o));
}

void ProcessGroup::barrier() { run(env_, "barrier", impl_->group->barrier()); }

void ProcessGroup::publish(const std::string& key, const std::string& bytes) {
  guarded(env_, "publishing to the store", [&] {
    impl_->store->set(key, std::vector<uint8_t>(bytes.begin(), bytes.end()));
  });
}

std::string ProcessGroup::fetch(const std::string& key) {
  std::string out;
  guarded(env_, fmt::format("fetching '{}' from the store", key).c_str(), [&] {
    impl_->store->wait({key}, timeout_of(env_));
    const std::vector<uint8_t> v = impl_->store->get(key);
    out.assign(v.begin(), v.end());
  });
  return out;
}

bool ProcessGroup::has(const std::string& key) {
  bool out = false;
  guarded(env_, "asking the store", [&] { out = impl_->store->check({key}); });
  return out;
}

int64_t ProcessGroup::add(const std::string& key, int64_t delta) {
  int64_t out = 0;
  guarded(env_, "counting in the store", [&] { out = impl_->store->add(key, delta); });
  return out;
}

#else  // a build without libgloo-dev: the one-process path only

bool distributed_available() { return false; }

struct ProcessGroup::Impl {};

ProcessGroup::ProcessGroup(const LaunchEnv& env) : env_(env) {
  throw UsageError(fmt::format("WORLD_SIZE={}: this build has no distributed backend (install libgloo-dev, "
                               "scripts/setup does, and build again)",
                               env.world_size));
}
ProcessGroup::~ProcessGroup() = default;
void ProcessGroup::all_reduce_sum(float*, size_t) {}
void ProcessGroup::all_reduce_sum(double*, size_t) {}
void ProcessGroup::all_reduce_max(double*, size_t) {}
void ProcessGroup::broadcast(float*, size_t, int) {}
void ProcessGroup::broadcast(double*, size_t, int) {}
void ProcessGroup::barrier() {}
void ProcessGroup::publish(const std::string&, const std::string&) {}
std::string ProcessGroup::fetch(const std::string&) { return {}; }
bool ProcessGroup::has(const std::string&) { return false; }
int64_t ProcessGroup::add(const std::string&, int64_t) { return 0; }

#endif

ProcessGroup* process_group() {
  // formed once, and never destroyed: a group whose peer died must not block the process's exit
  static std::once_flag once;
  static ProcessGroup* group = nullptr;
  std::call_once(once, [] {
    const LaunchEnv e = LaunchEnv::from_environment();
    if (e.distributed()) group = new ProcessGroup(e);
  });
  return group;
}

}  // namespace hipan
