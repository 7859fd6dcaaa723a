// Turning environment states into the padded tensors the Q-network reads (torch; core/learn only).
//
// A state is the last action (or the virtual start) plus the available nodes. In the tensor, the
// last node sits at position 0 and the available nodes follow in index order; node i attends to
// itself and to its successors in the state graph (the last node's successors are all available
// nodes by construction). Padding positions attend only to themselves and are never actions.
#pragma once
#include <torch/torch.h>

#include <vector>

#include "core/schedule/graph.hpp"

namespace aeos::learn {

enum class FeatureSet {
  kPaper,  ///< (GSD_nadir / GSD, f, t / period): the paper's node features
};
int feature_count(FeatureSet f);

struct StateView {
  const SchedulingGraph* graph = nullptr;
  int last = -1;                 ///< -1 at the virtual start
  std::vector<int> available;    ///< sorted node indices
};

struct Batch {
  torch::Tensor x;            ///< [B, n, F] float
  torch::Tensor bias;         ///< [B, 1, n, n] float: 0 where i attends to j, -1e9 elsewhere
  torch::Tensor actions;      ///< [B, n] bool: available nodes
};

/// Pads every state to the largest in the list. Without `with_bias`, bias stays undefined (for
/// callers that take it in rows, make_bias_rows).
Batch make_batch(const std::vector<const StateView*>& states, FeatureSet features, bool with_bias = true);

/// Rows [r0, r1) of one state's bias over n >= 1 + available positions: (r1 - r0) x n floats,
/// row-major, into `out`. make_batch builds its [n, n] block with it; large states take it a block
/// of rows at a time (QNetworkImpl::forward_rows) so that no [n, n] array is ever held.
void fill_bias_rows(const StateView& s, int64_t n, int64_t r0, int64_t r1, float* out);

/// Rows [r0, r1) of one unpadded state's bias as a [1, 1, r1 - r0, 1 + available] tensor.
torch::Tensor make_bias_rows(const StateView& s, int64_t r0, int64_t r1);

/// Sets torch's intra-op threads and keeps OpenBLAS (which torch calls for matrix products) to one
/// thread: its own spinning worker threads otherwise fight torch's for the two cores.
void set_compute_threads(int threads);

/// Position of node `v` in a state's tensor row (1 + its rank among the available nodes).
int position_of(const StateView& s, int v);

}  // namespace aeos::learn
