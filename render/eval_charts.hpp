// The evaluation's figures (like the paper's Figs. 4 and 5): for each case, grouped bars of the
// mean profit and the mean precision per algorithm and N, with 95 % intervals. Written by
// `aeos evaluate` beside summary.md. Lives in aeos_render_offscreen.
#pragma once
#include <string>
#include <vector>

#include "core/eval/evaluation.hpp"
#include "render/offscreen.hpp"

namespace aeos::render {

/// Writes DIR/profit-case<K>.png and DIR/precision-case<K>.png for every case in the rows, in the
/// config's algorithm order; returns the files written. Throws OutputError (a GL context or a file).
std::vector<std::string> write_eval_charts(const std::string& dir, const std::vector<EvalRow>& rows,
                                           const EvalConfig& config, GlProvider gl = GlProvider::kOsMesa);

}  // namespace aeos::render
