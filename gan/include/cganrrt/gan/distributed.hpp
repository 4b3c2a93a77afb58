#pragma once

#include <string>

namespace cganrrt::gan {

// Where a rank of data-parallel training is, read as torchrun sets it: RANK, WORLD_SIZE,
// MASTER_ADDR, MASTER_PORT and LOCAL_RANK (Slurm's srun or a shell loop can set the same). Rank 0
// hosts the rendezvous (a c10d TCPStore on MASTER_ADDR:MASTER_PORT); the ranks then talk through
// Gloo (ProcessGroupGloo) on the CPU.
struct DistributedEnv {
  int rank = 0;
  int world_size = 1;
  int local_rank = 0;
  std::string master_addr;
  int master_port = 0;
  // The store's and every collective's timeout: a rank that dies makes the others fail within it.
  // $CGANRRT_DIST_TIMEOUT_S, default 100 s.
  double timeout_s = 100.0;
  bool active() const { return world_size > 1; }
};

// The environment's rendezvous; world_size 1 (single process) when WORLD_SIZE is unset or 1.
// Throws core::InputError naming a variable that is missing or malformed.
DistributedEnv distributed_env_from_environment();

}  // namespace cganrrt::gan
