// odeval list: the built-in problems, integrators and references.
#include "common.hpp"

#include <odeval/reference/reference.hpp>

#include <iomanip>
#include <iostream>

namespace odeval::cli {

void add_list(CLI::App& app, Invocation& inv) {
  auto* cmd = app.add_subcommand("list", "List the built-in problems, integrators and references");
  auto what = std::make_shared<std::string>("all");
  cmd->add_option("what", *what, "problems, integrators, references or all")
      ->check(CLI::IsMember({"all", "problems", "integrators", "references"}));
  cmd->callback([&inv, what] {
    inv.action = [what] {
      auto show = [&](const char* section) { return *what == "all" || *what == section; };
      if (show("problems")) {
        std::cout << "Problems:\n";
        for (const auto& e : problem_catalog()) {
          std::cout << "  " << std::left << std::setw(28) << e.name << e.description << "\n";
        }
      }
      if (show("integrators")) {
        std::cout << "Integrators:\n";
        for (const auto& e : integrator_catalog()) {
          std::cout << "  " << std::left << std::setw(28) << e.name << e.summary << "\n";
          if (e.parameters.empty()) continue;
          std::cout << "  " << std::setw(28) << ""
                    << "parameters, as " << e.name << ":key=value,...:";
          for (const IntegratorParameter& p : e.parameters) {
            std::cout << " " << p.key << " (default " << p.default_value << ": " << p.meaning << ")";
          }
          std::cout << "\n";
        }
      }
      if (show("references")) {
        std::cout << "References:\n  " << std::left << std::setw(28) << "closed-form"
                  << "the exact solution, where the problem has one\n";
        for (const auto& e : reference_catalog()) {
          std::cout << "  " << std::left << std::setw(28) << e.name << e.summary << "\n";
        }
        std::cout << "Extended precision: long double only (no __float128 reference: in software it costs 45 "
                     "times\nlong double's time a spring evaluation, and rkf78-long-double's error, measured in every "
                     "study,\nis 1e-16 to 1e-14 of L on the built-in problems: docs/references.md).\n";
      }
      return 0;
    };
  });
}

}  // namespace odeval::cli
