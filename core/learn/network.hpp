// The Q-network of Sec. V (torch; include only inside core/learn): two single-layer Graph
// Attention layers (Velickovic et al. 2018) as embedding layers over the state graph's directed
// edges, then a fully connected head giving one Q value per node (docs/model.md, "Learning").
//
// Dense masked attention over a padded batch: x is [B, n, F]; bias is [B, 1, n, n], 0 where node i
// attends to node j (its successors in the state graph and itself) and -1e9 elsewhere, added to the
// scores before the softmax (one add instead of a mask per layer and head). Scores use the decomposition
// a^T [W h_i || W h_j] = a_1^T W h_i + a_2^T W h_j, so no [B, n, n, 2F] tensor is ever formed.
#pragma once
#include <torch/torch.h>

#include <functional>

namespace aeos::learn {

/// Rows [r0, r1) of one state's attention bias, [1, 1, r1 - r0, n] (see make_bias_rows).
using BiasRows = std::function<torch::Tensor(int64_t r0, int64_t r1)>;

struct GatLayerImpl : torch::nn::Module {
  /// in_features -> heads x out_features; heads are concatenated (concat) or averaged.
  GatLayerImpl(int64_t in_features, int64_t out_features, int64_t heads, bool concat);
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& bias);
  /// The same layer for one state (x is [1, n, F]), attention taken `rows` rows at a time: the
  /// bias and the scores never exist as [n, n], so memory grows with n, not n^2 (issue 7: N = 2000
  /// is about 6000 nodes, whose dense bias alone would be 144 MB). Each row's softmax and weighted
  /// sum are independent of the others, so this is the dense forward, reordered.
  torch::Tensor forward_rows(const torch::Tensor& x, const BiasRows& bias_rows, int64_t rows);

  int64_t in_features, out_features, heads;
  bool concat;
  torch::nn::Linear W{nullptr};  ///< shared linear map, no bias
  torch::Tensor a_src;           ///< [heads, out]: the attending node's half of a
  torch::Tensor a_dst;           ///< [heads, out]: the neighbour's half of a
  torch::Tensor bias;            ///< [heads * out] or [out]
};
TORCH_MODULE(GatLayer);

struct NetConfig {
  int64_t features = 3;   ///< node feature count (paper preset: GSD, f, t)
  int64_t hidden = 32;    ///< width of each attention head
  int64_t heads = 1;      ///< heads of both GAT layers (first concatenated, second averaged)
};

struct QNetworkImpl : torch::nn::Module {
  explicit QNetworkImpl(const NetConfig& c);
  /// Q value of every node, [B, n] (padding and non-actions are masked by the caller).
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& bias);
  /// forward() for one state with attention in blocks of `rows` rows (GatLayerImpl::forward_rows).
  torch::Tensor forward_rows(const torch::Tensor& x, const BiasRows& bias_rows, int64_t rows);

  NetConfig config;
  GatLayer gat1{nullptr}, gat2{nullptr};
  torch::nn::Linear head{nullptr};
};
TORCH_MODULE(QNetwork);

}  // namespace aeos::learn
