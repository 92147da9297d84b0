#pragma once
// The files one command reads and the files it will write -- every derived
// output too (figure data, reports, figures, shards, run folders) -- checked
// against each other before anything is written (docs/reliability.md, "Outputs
// never replace inputs"). Files are compared by device and inode (stat follows
// symbolic links, and a hard link has the input's inode), so `--out g.csv` over
// the log g.csv, a link to it, or a folder that is an input folder under
// another name are all refused; two outputs that name the same file are too.

#include <string>
#include <vector>

namespace ehagp {

struct RolePath {
  std::string path;
  std::string what;  // for messages: "--out", "the figure data", "the shard folder"
};

// InputError naming both paths when an output is an input (the same device and
// inode), or two outputs are the same file (the same inode, or the same path
// once made absolute and normal when neither exists yet). Paths that do not
// exist are not inputs of anything; empty paths are skipped.
void refuse_outputs_over_inputs(const std::vector<RolePath>& outputs, const std::vector<RolePath>& inputs);

}  // namespace ehagp
