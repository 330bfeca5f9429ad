#include "arcverify/methods/named_variant.hpp"

#include <map>

#include "arcverify/methods/catalogue.hpp"

namespace arcverify {
namespace {

std::map<std::string, VariantSpec>& variants() {
  static std::map<std::string, VariantSpec> v;
  return v;
}

bool same(const VariantSpec& a, const VariantSpec& b) {
  return a.name == b.name && a.base == b.base && a.assignments == b.assignments;
}

}  // namespace

void add_variant(const VariantSpec& spec) {
  if (const auto it = variants().find(spec.name); it != variants().end()) {
    if (same(it->second, spec)) return;
    throw InvalidInput("variant '" + spec.name + "' is declared twice, differently");
  }
  check_user_method_name(spec.name, "variant");
  if (find_method(spec.name))
    throw InvalidInput("variant '" + spec.name + "': the name of a method already; choose another");
  const MethodSpec* base = find_method(spec.base);
  if (!base)
    throw InvalidInput("variant '" + spec.name + "': method '" + spec.base +
                       "' is not a method of the catalogue");
  if (base->role == MethodRole::reference)
    throw InvalidInput("variant '" + spec.name + "': " + spec.base +
                       " is the reference; a variant of it would be a second one (its options "
                       "are set with -o " +
                       spec.base + ".key=value)");
  OptionOverrides overrides;
  for (const auto& a : spec.assignments) add_override(overrides, spec.base + "." + a);
  MethodSpec variant = *base;
  variant.options = with_defaults(base->options, merged_options(*base, overrides));
  variant.name = spec.name;
  std::string changed;
  for (const auto& a : spec.assignments) changed += (changed.empty() ? "" : ", ") + a;
  variant.description = "variant of " + spec.base + (changed.empty() ? "" : ": " + changed);
  variants()[spec.name] = spec;
  add_method(std::move(variant));
}

}  // namespace arcverify
