// slungsim schema: every scenario key (unit, default, domain, kinds, doc), gains included, from
// the key tables (worlds/ScenarioSchema.hpp).

#include <iostream>

#include "Command.hpp"
#include "ExitCodes.hpp"
#include "worlds/ScenarioSchema.hpp"

namespace slungsim::cli {

void addSchemaCommand(CLI::App& app, CommandList& commands) {
  auto format = std::make_shared<std::string>("markdown");
  CLI::App* schema = app.add_subcommand(
      "schema", "list every scenario key: unit, default, domain, kinds, meaning (gains included)");
  schema->add_option("--format", *format, "markdown or json")
      ->check(CLI::IsMember({"markdown", "json"}))
      ->capture_default_str();
  commands.push_back({schema, [format] {
                        std::cout << (*format == "json" ? schemaJson() : schemaMarkdown());
                        return exit_code::kOk;
                      }});
}

}  // namespace slungsim::cli
