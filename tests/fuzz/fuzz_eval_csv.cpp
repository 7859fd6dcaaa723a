// libFuzzer target: lines of an evaluation journal (results.csv) -> eval_row_from_csv, the reader
// `aeos evaluate` uses when it resumes or merges; the rows read are then summarised
// (eval_summary_markdown) as a resumed run does with whatever its journal held.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/eval/evaluation.hpp"
#include "core/io/errors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<aeos::EvalRow> rows;
  size_t pos = 0;
  int line_no = 1;
  while (pos <= text.size() && rows.size() < 64) {
    size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) nl = text.size();
    try {
      const aeos::EvalRow r = aeos::eval_row_from_csv(text.substr(pos, nl - pos), "results.csv", ++line_no);
      (void)aeos::eval_row_to_csv(r);
      rows.push_back(r);
    } catch (const aeos::InputError&) {
    }
    pos = nl + 1;
  }
  if (!rows.empty()) {
    aeos::EvalConfig c;
    c.instances = 2;
    (void)aeos::eval_summary_markdown(rows, c, 1.0);
  }
  return 0;
}
