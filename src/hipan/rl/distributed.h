// training and evaluation across processes and machines (issue #47), on torch's own distributed
// engine: c10d's ProcessGroupGloo over a TCPStore rendezvous, launched by torchrun's variables.
// The header is torch-free, so that the benchmark's sharding (apps/) can use it; the group's
// operations take raw buffers.
#pragma once

#include <chrono>
#include <memory>
#include <string>
#include <vector>

namespace hipan {

/// torchrun's launch variables (WORLD_SIZE, RANK, LOCAL_RANK, MASTER_ADDR, MASTER_PORT), plus
/// HIPAN_DIST_TIMEOUT (seconds a collective or the rendezvous waits for the other ranks).
struct LaunchEnv {
  int world_size{1}, rank{0}, local_rank{0};
  std::string master_addr{"127.0.0.1"};
  int master_port{29500};
  double timeout_s{120};
  /// From the process's environment: with none of the variables set, one process (world size 1).
  /// A malformed or inconsistent variable is a UsageError naming it and the expected form.
  static LaunchEnv from_environment();
  bool distributed() const { return world_size > 1; }
};

/// Whether this build has the Gloo backend (libgloo-dev found at configure time).
bool distributed_available();

/// One rank's membership of the run's process group. Every collective is called by every rank in
/// the same order; a rank that died or hangs past the timeout makes it throw Error naming the
/// operation, this rank and the timeout, so the run stops instead of hanging.
class ProcessGroup {
 public:
  /// The rendezvous: rank 0 serves the store at MASTER_ADDR:MASTER_PORT, every rank connects
  /// and the group forms, or Error within the timeout.
  explicit ProcessGroup(const LaunchEnv& env);
  ~ProcessGroup();
  ProcessGroup(const ProcessGroup&) = delete;
  ProcessGroup& operator=(const ProcessGroup&) = delete;

  int rank() const { return env_.rank; }
  int size() const { return env_.world_size; }
  const LaunchEnv& env() const { return env_; }

  /// In place, element-wise over the ranks.
  void all_reduce_sum(float* data, size_t n);
  void all_reduce_sum(double* data, size_t n);
  void all_reduce_max(double* data, size_t n);
  /// Rank `root`'s values to every rank.
  void broadcast(float* data, size_t n, int root = 0);
  void broadcast(double* data, size_t n, int root = 0);
  void barrier();
  /// Bytes through the store: one rank publishes, any other fetches (waiting up to the timeout).
  void publish(const std::string& key, const std::string& bytes);
  std::string fetch(const std::string& key);
  /// Whether the store holds `key` now (no wait).
  bool has(const std::string& key);
  /// The store's counter `key` plus delta, atomically (0 adds nothing: a read); a rank's heartbeat.
  int64_t add(const std::string& key, int64_t delta);

 private:
  struct Impl;
  LaunchEnv env_;
  std::unique_ptr<Impl> impl_;
};

/// The group's size (1 without one) and this process's rank (0 without one).
inline int world_size_of(const ProcessGroup* group) { return group == nullptr ? 1 : group->size(); }
inline int rank_of(const ProcessGroup* group) { return group == nullptr ? 0 : group->rank(); }

/// The process's group, formed on the first call from the launch variables; nullptr for a
/// one-process run (WORLD_SIZE unset or 1). A build without Gloo refuses WORLD_SIZE > 1.
ProcessGroup* process_group();

/// A free tcp port on 127.0.0.1 (torchrun --standalone's way: bind port 0, read it back, close);
/// Error when there is none.
int free_loopback_port();

/// "rank R of W: " for a distributed run's messages ("" for one process).
std::string rank_prefix(const ProcessGroup* group);

}  // namespace hipan
