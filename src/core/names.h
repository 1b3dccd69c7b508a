// The one name rule of domain-infer: every object, predicate, action and type name a file or an
// importer brings in is a PDDL name, so that whatever is loaded can be written as PDDL and read
// back (by our parser or any planner's) as the same thing:
//   - a letter, then letters, digits, '-' and '_' (no spaces, parentheses, ';', '?', ':', control
//     characters or anything beyond ASCII);
//   - unique without regard to case within its file, since PDDL is case-insensitive ("B0" and "b0"
//     would be one object to a planner).
#pragma once

#include <map>
#include <string>
#include <string_view>

namespace di {

bool is_pddl_name(std::string_view name);

// The same name as PDDL reads it (ASCII letters lowered).
std::string pddl_folded(std::string_view name);

// Throws InputError "<file>: <field>: <what> '<name>' is not a PDDL name (...)" unless
// is_pddl_name. `file` may be empty (a name from a flag or a program), `field` too.
void check_pddl_name(std::string_view name, const std::string& what, const std::string& file,
                     const std::string& field);

// Names declared in one scope (a file's objects, a vocabulary's predicates), checked as they come:
// each a PDDL name, none equal to an earlier one without regard to case.
class NameScope {
 public:
  explicit NameScope(std::string what) : what_(std::move(what)) {}
  // Throws InputError naming the file and field and, for a clash, the earlier declaration's field.
  void declare(std::string_view name, const std::string& file, const std::string& field);
  bool contains(std::string_view name) const { return seen_.count(pddl_folded(name)) > 0; }

 private:
  std::string what_;
  std::map<std::string, std::string> seen_;  // folded name -> the field that declared it
};

}  // namespace di
