#include "core/learn/network.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace aeos::learn {

GatLayerImpl::GatLayerImpl(int64_t in, int64_t out, int64_t h, bool cat)
    : in_features(in), out_features(out), heads(h), concat(cat) {
  W = register_module("W", torch::nn::Linear(torch::nn::LinearOptions(in, h * out).bias(false)));
  // Glorot-uniform like the reference implementation.
  const double bound = std::sqrt(6.0 / static_cast<double>(out + 1));
  a_src = register_parameter("a_src", torch::empty({h, out}).uniform_(-bound, bound));
  a_dst = register_parameter("a_dst", torch::empty({h, out}).uniform_(-bound, bound));
  bias = register_parameter("bias", torch::zeros({cat ? h * out : out}));
}

torch::Tensor GatLayerImpl::forward(const torch::Tensor& x, const torch::Tensor& bias_mask) {
  const int64_t b = x.size(0), n = x.size(1);
  const torch::Tensor wh = W(x).view({b, n, heads, out_features});         // [B, n, H, F]
  const torch::Tensor s_src = (wh * a_src).sum(-1).permute({0, 2, 1});      // [B, H, n]
  const torch::Tensor s_dst = (wh * a_dst).sum(-1).permute({0, 2, 1});      // [B, H, n]
  torch::Tensor e = torch::leaky_relu(s_src.unsqueeze(-1) + s_dst.unsqueeze(-2), 0.2);  // [B, H, n, n]
  const torch::Tensor alpha = torch::softmax(e + bias_mask, -1);
  torch::Tensor out = torch::matmul(alpha, wh.permute({0, 2, 1, 3}));       // [B, H, n, F]
  out = concat ? out.permute({0, 2, 1, 3}).reshape({b, n, heads * out_features}) : out.mean(1);
  return out + bias;
}

torch::Tensor GatLayerImpl::forward_rows(const torch::Tensor& x, const BiasRows& bias_rows, int64_t rows) {
  const int64_t n = x.size(1);
  const torch::Tensor wh = W(x).view({1, n, heads, out_features});
  const torch::Tensor s_src = (wh * a_src).sum(-1).permute({0, 2, 1});  // [1, H, n]
  const torch::Tensor s_dst = (wh * a_dst).sum(-1).permute({0, 2, 1}).unsqueeze(-2);  // [1, H, 1, n]
  const torch::Tensor whp = wh.permute({0, 2, 1, 3});                   // [1, H, n, F]
  std::vector<torch::Tensor> parts;
  for (int64_t r0 = 0; r0 < n; r0 += rows) {
    const int64_t r1 = std::min(n, r0 + rows);
    const torch::Tensor e = torch::leaky_relu(s_src.slice(2, r0, r1).unsqueeze(-1) + s_dst, 0.2);  // [1, H, c, n]
    parts.push_back(torch::matmul(torch::softmax(e + bias_rows(r0, r1), -1), whp));                // [1, H, c, F]
  }
  torch::Tensor out = torch::cat(parts, 2);
  out = concat ? out.permute({0, 2, 1, 3}).reshape({1, n, heads * out_features}) : out.mean(1);
  return out + bias;
}

QNetworkImpl::QNetworkImpl(const NetConfig& c) : config(c) {
  gat1 = register_module("gat1", GatLayer(c.features, c.hidden, c.heads, true));
  gat2 = register_module("gat2", GatLayer(c.hidden * c.heads, c.hidden, c.heads, false));
  head = register_module("head", torch::nn::Linear(c.hidden, 1));
}

torch::Tensor QNetworkImpl::forward(const torch::Tensor& x, const torch::Tensor& bias_mask) {
  torch::Tensor h = torch::elu(gat1(x, bias_mask));
  h = torch::elu(gat2(h, bias_mask));
  return head(h).squeeze(-1);
}

torch::Tensor QNetworkImpl::forward_rows(const torch::Tensor& x, const BiasRows& bias_rows, int64_t rows) {
  torch::Tensor h = torch::elu(gat1->forward_rows(x, bias_rows, rows));
  h = torch::elu(gat2->forward_rows(h, bias_rows, rows));
  return head(h).squeeze(-1);
}

}  // namespace aeos::learn
