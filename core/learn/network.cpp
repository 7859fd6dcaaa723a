#include "core/learn/network.hpp"

#include <cmath>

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

}  // namespace aeos::learn
