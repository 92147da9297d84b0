#pragma once
// Reader of the scikit-learn reference data under tests/data/gp/ (format in
// tools/gp_reference.py): metadata lines "# key=value", then "add,x...,y" and
// "predict,x...,mean,latent_variance" in replay order.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "ehagp/gp/gp_hyperparameters.hpp"
#include "ehagp/gp/window_policy.hpp"

namespace ehagp::test {

struct ReferenceOp {
  bool is_add = false;
  std::vector<double> x;
  double y = 0.0;         // add
  double mean = 0.0;      // predict
  double variance = 0.0;  // predict, latent
};

struct ReferenceSet {
  std::string name;
  std::size_t dim = 0;
  std::size_t capacity = 0;
  WindowPolicyKind policy = WindowPolicyKind::kFifo;
  GpHyperparameters hyperparameters;
  double prior_mean = 0.0;
  std::vector<ReferenceOp> ops;
};

inline std::vector<double> split_numbers(const std::string& text, char sep) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, sep)) out.push_back(std::stod(item));
  return out;
}

inline ReferenceSet load_reference_set(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path.string());
  ReferenceSet set;
  set.name = path.stem().string();
  std::map<std::string, std::string> meta;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    if (line[0] == '#') {
      const auto eq = line.find('=');
      if (eq != std::string::npos) meta[line.substr(2, eq - 2)] = line.substr(eq + 1);
      continue;
    }
    const auto comma = line.find(',');
    const std::string kind = line.substr(0, comma);
    std::vector<double> values = split_numbers(line.substr(comma + 1), ',');
    ReferenceOp op;
    op.is_add = kind == "add";
    if (!op.is_add && kind != "predict") throw std::runtime_error("bad line in " + path.string());
    const std::size_t tail = op.is_add ? 1 : 2;
    op.x.assign(values.begin(), values.end() - static_cast<std::ptrdiff_t>(tail));
    if (op.is_add) {
      op.y = values.back();
    } else {
      op.mean = values[values.size() - 2];
      op.variance = values.back();
    }
    set.ops.push_back(std::move(op));
  }
  set.dim = std::stoul(meta.at("dim"));
  set.capacity = std::stoul(meta.at("capacity"));
  set.policy = parse_mode<WindowPolicyKind>("policy", meta.at("policy"));
  set.hyperparameters.noise_std = std::stod(meta.at("noise_std"));
  set.hyperparameters.signal_std = std::stod(meta.at("signal_std"));
  set.hyperparameters.lengthscales = split_numbers(meta.at("lengthscales"), ';');
  set.prior_mean = std::stod(meta.at("prior_mean"));
  return set;
}

inline std::vector<std::filesystem::path> reference_files(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() == ".csv") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace ehagp::test
