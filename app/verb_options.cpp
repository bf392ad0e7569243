#include "verbs.hpp"

namespace granudamp {

void addOverrides(CLI::App* verb, std::vector<std::string>& overrides) {
  verb->add_option("--set", overrides, "override one key: PATH=VALUE (VALUE is JSON)")
      ->type_name("PATH=VALUE")
      ->take_all()
      ->allow_extra_args(false);
}

void addJobs(CLI::App* verb, int& jobs, const char* description) {
  verb->add_option("--jobs", jobs, description)->check(CLI::Range(1, 1024));
}

}  // namespace granudamp
