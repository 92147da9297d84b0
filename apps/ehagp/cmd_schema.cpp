// `ehagp schema --json`: the schemas of metrics.json (and runs.csv's metric
// columns) and of log.csv, with units, for scripts that read the outputs.

#include <iostream>

#include "command.hpp"
#include "ehagp/io/record_schema.hpp"

namespace ehagp::cli {

void add_schema_command(CLI::App& app, Action& action) {
  CLI::App* cmd = app.add_subcommand("schema", "the fields of metrics.json, runs.csv and log.csv: name, unit, format");
  auto json = std::make_shared<bool>(false);
  cmd->add_flag("--json", *json, "print them as one JSON object (the only form)")->required();
  cmd->callback([&action, json] {  // json captured: the flag writes into it while parsing
    if (!*json) return;           // --json is required: CLI11 has refused the command line already
    action = [] {
      std::cout << schema_json();
      return kExitOk;
    };
  });
}

}  // namespace ehagp::cli
