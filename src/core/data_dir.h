// Where the shipped data (data/robots, data/domains, data/pddl, data/models, ...) is found: the one
// resolver every layer, test and benchmark uses.
#pragma once

#include <string>
#include <string_view>

namespace di {

// $DI_DATA_DIR when it is set and not empty, else the source tree's data/ (compiled in). Read on
// every call, so a change of the environment applies to the next lookup.
std::string data_dir();

// `relative` under data_dir(): data_path("robots/panda.urdf").
std::string data_path(std::string_view relative);

}  // namespace di
