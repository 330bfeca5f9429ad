// Every method's option table (option_table.hpp) tested from the table itself, so that a new row
// is tested: each range refused just past each end and accepted just inside, each string's
// allowed values accepted and another refused; and the defaults equal to what the results of the
// build before the table echoed (tests/data/method_options_echoed.json, one case, n = 5).
#define BOOST_TEST_MODULE method_options
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "arcverify/methods/catalogue.hpp"
#include "arcverify/methods/typed_override.hpp"

using namespace arcverify;

namespace {

// Every method of the catalogue and every nlopt:NAME of this build.
std::vector<const MethodSpec*> every_method() {
  std::vector<std::string> names = method_names();
  for (const auto& n : nlopt_algorithm_methods()) names.push_back(n);
  std::vector<const MethodSpec*> out;
  for (const auto& n : names) out.push_back(find_method(n));
  return out;
}

bool accepted(const MethodSpec& spec, const std::string& key, const OptionValue& value) {
  Options o = default_options(spec.options);
  for (auto& [k, v] : o) {
    if (k == key) v = value;
  }
  try {
    check_options(spec.options, o, spec.name);
    return true;
  } catch (const InvalidInput&) {
    return false;
  }
}

// The values just inside and just past each finite end of a number's row.
struct Probe {
  OptionValue value;
  bool inside;
  std::string what;
};
std::vector<Probe> probes(const OptionRow& row) {
  std::vector<Probe> out;
  const bool integer = std::holds_alternative<long long>(row.value);
  auto value = [&](double x) {
    return integer ? OptionValue(static_cast<long long>(x)) : OptionValue(x);
  };
  auto below = [&](double x) { return integer ? x - 1 : std::nextafter(x, -HUGE_VAL); };
  auto above = [&](double x) { return integer ? x + 1 : std::nextafter(x, HUGE_VAL); };
  if (std::isfinite(row.min)) {
    const double first = row.min_open ? above(row.min) : row.min;
    const double past = row.min_open ? row.min : below(row.min);
    out.push_back({value(first), true, "just inside the lower end"});
    if (!(row.or_value && *row.or_value == past))
      out.push_back({value(past), false, "just past the lower end"});
  }
  if (std::isfinite(row.max)) {
    out.push_back({value(row.max), true, "the upper end"});
    out.push_back({value(above(row.max)), false, "just past the upper end"});
  }
  if (row.or_value) out.push_back({value(*row.or_value), true, "the value besides the range"});
  return out;
}

}  // namespace

BOOST_AUTO_TEST_CASE(every_rows_range_is_refused_just_past_each_end_and_accepted_inside) {
  int probed = 0;
  for (const MethodSpec* spec : every_method()) {
    BOOST_TEST_REQUIRE(spec);
    BOOST_CHECK_NO_THROW(check_options(spec->options, default_options(spec->options), spec->name));
    for (const auto& row : spec->options) {
      BOOST_TEST(!row.meaning.empty(), spec->name << "." << row.key << " has no meaning");
      if (std::holds_alternative<std::string>(row.value)) {
        for (const auto& a : row.allowed) {
          BOOST_TEST(accepted(*spec, row.key, a), spec->name << "." << row.key << " = " << a);
          ++probed;
        }
        const std::string other = std::get<std::string>(row.value) + "x";
        BOOST_TEST(!accepted(*spec, row.key, other),
                   spec->name << "." << row.key << " = " << other);
        continue;
      }
      BOOST_TEST((std::isfinite(row.min) || std::isfinite(row.max)),
                 spec->name << "." << row.key << ": a number without a range");
      for (const Probe& p : probes(row)) {
        BOOST_TEST(accepted(*spec, row.key, p.value) == p.inside,
                   spec->name << "." << row.key << " = " << value_text(p.value) << " (" << p.what
                              << ", allowed " << allowed_text(row) << ")");
        ++probed;
      }
    }
  }
  BOOST_TEST(probed > 200);
}

// A refusal says the method, the key, what is allowed and the value, and the text parser refuses
// what the check refuses.
BOOST_AUTO_TEST_CASE(a_refused_value_names_the_option_what_is_allowed_and_the_value) {
  OptionOverrides overrides;
  try {
    add_override(overrides, "ipopt.nodes=1");
    BOOST_ERROR("ipopt.nodes=1 accepted");
  } catch (const InvalidInput& e) {
    BOOST_TEST(std::string(e.what()).find("ipopt.nodes must be in [2, 100000], got 1") !=
                   std::string::npos,
               e.what());
  }
  try {
    add_override(overrides, "general_poly.degree=2");
    BOOST_ERROR("general_poly.degree=2 accepted");
  } catch (const InvalidInput& e) {
    BOOST_TEST(std::string(e.what()).find("0 or [3, 24], got 2") != std::string::npos, e.what());
  }
  BOOST_CHECK_NO_THROW(add_override(overrides, "general_poly.degree=0"));
  BOOST_CHECK_NO_THROW(add_override(overrides, "ipopt.nodes=2"));
  BOOST_TEST(overrides.at("ipopt").size() == 1u);
  BOOST_TEST((overrides.at("ipopt")[0].second == OptionValue(2LL)));
}

// A refused override leaves the overrides as they were.
BOOST_AUTO_TEST_CASE(a_refused_override_leaves_nothing_behind) {
  OptionOverrides overrides;
  BOOST_CHECK_THROW(add_override(overrides, "ipopt.nodes=1"), InvalidInput);
  BOOST_TEST(overrides.count("ipopt") == 0u);
  BOOST_CHECK_THROW(add_override(overrides, "ipopt", "nodes", OptionValue(1LL)), InvalidInput);
  BOOST_TEST(overrides.count("ipopt") == 0u);
}

// A typed value (a grid's TOML, a manifest's JSON) gives what its text gives, under the same
// checks: an integer for a number is the number, any other type is refused naming the option.
BOOST_AUTO_TEST_CASE(a_typed_override_is_checked_as_its_text) {
  OptionOverrides text, typed;
  add_override(text, "ipopt.tol=1");
  add_override(typed, "ipopt", "tol", OptionValue(1LL));
  add_override(text, "ipopt.mu_strategy=adaptive");
  add_override(typed, "ipopt", "mu_strategy", OptionValue(std::string("adaptive")));
  add_override(text, "general_poly.degree=7");
  add_override(typed, "general_poly", "degree", OptionValue(7LL));
  BOOST_TEST((text == typed));
  BOOST_TEST((typed.at("ipopt")[0].second == OptionValue(1.0)));
  const std::pair<OptionValue, const char*> refused[] = {
      {OptionValue(1.5), "option 'ipopt.max_iter': must be an integer, got 1.5"},
      {OptionValue(std::string("9")), "option 'ipopt.max_iter': must be an integer, got 9"},
      {OptionValue(-1LL), "ipopt.max_iter must be in [0, 2147483647], got -1"}};
  for (const auto& [value, says] : refused) {
    try {
      add_override(typed, "ipopt", "max_iter", value);
      BOOST_ERROR("ipopt.max_iter = " << value_text(value) << " accepted");
    } catch (const InvalidInput& e) {
      BOOST_TEST(std::string(e.what()).find(says) != std::string::npos, e.what());
    }
  }
  BOOST_CHECK_THROW(add_override(typed, "ipopt", "toll", OptionValue(1.0)), InvalidInput);
  BOOST_CHECK_THROW(add_override(typed, "nope", "tol", OptionValue(1.0)), InvalidInput);
}

// The defaults, key for key in order and of the same type, as the results of a sweep echoed them
// before the table existed (the JSON on disk stays byte-compatible, docs/design.md §4.3), and
// what a run echoes now.
BOOST_AUTO_TEST_CASE(the_defaults_are_what_the_results_echo) {
  std::ifstream in(ARCVERIFY_SOURCE_DIR "/tests/data/method_options_echoed.json");
  const auto echoed = nlohmann::json::parse(in);
  BOOST_TEST_REQUIRE(echoed.size() > 20u);
  for (const auto& [name, list] : echoed.items()) {
    const MethodSpec* spec = find_method(name);
    BOOST_TEST_REQUIRE(spec, name);
    const Options defaults = default_options(spec->options);
    BOOST_TEST(defaults.size() == list.size(), name);
    for (std::size_t i = 0; i < std::min(defaults.size(), list.size()); ++i) {
      const auto& [key, value] = defaults[i];
      const auto& want = list[i][1];
      const bool same =
          std::holds_alternative<long long>(value)
              ? want.is_number_integer() && want.get<long long>() == std::get<long long>(value)
          : std::holds_alternative<double>(value)
              ? want.is_number_float() && want.get<double>() == std::get<double>(value)
              : want.is_string() && want.get<std::string>() == std::get<std::string>(value);
      BOOST_TEST((key == list[i][0].get<std::string>() && same),
                 name << " option " << i << ": " << key << " = " << value_text(value) << ", echoed "
                      << list[i].dump());
    }
  }
  const MethodResult r = run_method(*find_method("ipopt"), {5, 5.0, 1.0, 1.0}, {});
  BOOST_TEST(r.status == Status::ok, r.message);
  BOOST_TEST((r.options == default_options(find_method("ipopt")->options)));
}
