// The SLURM engine of `collapse run --engine slurm`: the cases not done yet
// go to the cluster as one job array (one array task per run, an MPI run
// through srun when ranks > 1), and this process follows the tasks with
// squeue, mapping them onto the run states of the local engine:
//   queued (PENDING, ...)              -> pending
//   RUNNING, COMPLETING, SUSPENDED ... -> running
//   left the queue, result file 0      -> done
//   left the queue, result file != 0   -> failed (with the tail of the log)
//   left the queue without a result    -> pending again (node failure: a
//                                         rerun resubmits and resumes)
// A rerun follows tasks still queued instead of submitting them twice, and
// submits what is pending or (with --retry-failed) failed. Ctrl-C stops the
// following only: the jobs stay on the cluster.
#pragma once

#include "run/Engine.hpp"

namespace gc {

RunSummary runCasesOnSlurm(const std::vector<std::filesystem::path>& cases,
                           const RunOptions& options, std::ostream& out,
                           const std::atomic<bool>& stop);

}  // namespace gc
