#pragma once
// A batch of runs.csv rows as one byte string, the form a Dask task's rows travel in from a worker to
// the driver (SweepPlan.run_batch -> SweepJournal.record_batch): for each row its field count, then
// for each field its length in bytes and its bytes; counts and lengths 4 bytes each, little-endian.
// One bytes object is pickled, sent and unpickled as a copy; a list of 2 000 rows of 31 str each is
// 62 000 objects, each made, pickled, sized by Dask and unpickled (docs/benchmarks.md, round eight).

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace ehagp::python {

inline void append_count(std::string& out, std::size_t n) {
  if (n > UINT32_MAX) throw std::length_error("a runs.csv field or row over 4 GiB cannot be packed");
  for (int shift = 0; shift < 32; shift += 8) out.push_back(static_cast<char>((n >> shift) & 0xffU));
}

inline void append_row(std::string& out, const std::vector<std::string>& row) {
  append_count(out, row.size());
  for (const std::string& field : row) {
    append_count(out, field.size());
    out += field;
  }
}

// The rows of `packed` in order; std::invalid_argument (ValueError in Python) naming the row where
// the bytes end early, so a payload that is not run_batch's is refused before any row is recorded.
inline std::vector<std::vector<std::string>> unpack_rows(std::string_view packed) {
  std::vector<std::vector<std::string>> rows;
  std::size_t at = 0;
  const auto count = [&](const char* what) {
    if (packed.size() - at < 4) {
      throw std::invalid_argument("packed rows: the bytes end inside row " + std::to_string(rows.size()) + " (its " +
                                  what + "): record_batch takes SweepPlan.run_batch's bytes unchanged");
    }
    std::uint32_t n = 0;
    for (int k = 0; k < 4; ++k) n |= std::uint32_t{static_cast<unsigned char>(packed[at + k])} << (8 * k);
    at += 4;
    return std::size_t{n};
  };
  while (at < packed.size()) {
    const std::size_t fields = count("field count");
    std::vector<std::string> row;
    row.reserve(std::min(fields, (packed.size() - at) / 4));  // a field takes at least its 4-byte length
    for (std::size_t f = 0; f < fields; ++f) {
      const std::size_t length = count("field length");
      if (packed.size() - at < length) {
        throw std::invalid_argument("packed rows: field " + std::to_string(f) + " of row " +
                                    std::to_string(rows.size()) + " runs past the end of the bytes: record_batch "
                                    "takes SweepPlan.run_batch's bytes unchanged");
      }
      row.emplace_back(packed.substr(at, length));
      at += length;
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace ehagp::python
