#include "figure_columns.hpp"

#include <sys/types.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <limits>

#include "ehagp/record/log_csv_writer.hpp"

namespace ehagp::cli {
namespace {

// Writes size bytes at offset of fd, resuming after a short write or a signal.
bool pwrite_all(int fd, const char* data, std::size_t size, off_t offset) {
  while (size > 0) {
    const ssize_t n = ::pwrite(fd, data, size, offset);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    data += n;
    size -= static_cast<std::size_t>(n);
    offset += n;
  }
  return true;
}

}  // namespace

void ColumnKeeper::on_tick(const TickRecord& row) {
  if (full_) return;
  if (values_.size() + kLogValueColumns > kMaxKeptValues) {
    full_ = true;
    std::vector<double>().swap(values_);
    return;
  }
  for (const double v : log_row_values(row)) {
    values_.push_back(std::isfinite(v) ? v : std::numeric_limits<double>::quiet_NaN());
  }
}

std::string column_file_head(const std::vector<RunColumns>& runs) {
  const std::string& header = log_csv_header();
  std::string head = "ehagp figure columns 1\n" + header.substr(0, header.rfind(',')) + "\n";  // without flags
  for (const RunColumns& r : runs) {
    head += std::to_string(r.dir) + " " + std::to_string(r.values.size() / kLogValueColumns) + " " + r.name + "\n";
  }
  return head + "\n";
}

bool write_column_file(int fd, const std::vector<RunColumns>& runs) {
  const std::string head = column_file_head(runs);
  bool ok = pwrite_all(fd, head.data(), head.size(), 0);
  off_t at = static_cast<off_t>(head.size());
  for (const RunColumns& r : runs) {
    if (!ok) break;
    const std::size_t bytes = r.values.size() * sizeof(double);
    ok = pwrite_all(fd, reinterpret_cast<const char*>(r.values.data()), bytes, at);
    at += static_cast<off_t>(bytes);
  }
  if (!ok) static_cast<void>(::ftruncate(fd, 0));
  return ok;
}

}  // namespace ehagp::cli
