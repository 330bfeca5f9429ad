#pragma once
// The table of checks (docs/design.md §5): one entry per kind of flag the comparison raises,
// with the methods it applies to, the tolerances it is judged by and its meaning. The
// comparison raises flags by entry, and JUnit's test cases, the report's tolerance table,
// summary.json's "tolerances" and `arcverify checks` are all made from the table, so a check
// cannot be half-added: a kind added to the enum needs its entry (a static_assert on the
// table's size) and the comparison's word on where it is raised (an exhaustive switch).
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "arcverify/methods/catalogue.hpp"
#include "arcverify/methods/method_tolerances.hpp"
#include "arcverify/results/result_fields.hpp"

namespace arcverify {

// In the table's order, which is the order of a method's JUnit test cases.
enum class CheckKind : std::uint8_t {
  status,
  reference,
  unproved,
  s_max_error,
  lambda1_error,
  lambda2_error,
  infeasible,
  end_velocity,
  consistency,
  active_bound,
  claim,
  erratum,
  below_two_term,
  above_limit,
  brackets_apart,
  transcription_gap,
};
inline constexpr std::size_t check_kind_count = 16;

// Whom a check applies to: the catalogue's roles (the bound role by what it answers), and
// external candidates, whose results claim an s_max (a bit set; see applies_to()).
namespace check_target {
inline constexpr std::uint16_t reference = 1U << 0U;
inline constexpr std::uint16_t subject = 1U << 1U;
inline constexpr std::uint16_t printed = 1U << 2U;
inline constexpr std::uint16_t optimizer = 1U << 3U;
inline constexpr std::uint16_t polynomial_bound = 1U << 4U;
inline constexpr std::uint16_t transcription_bound = 1U << 5U;
inline constexpr std::uint16_t limit_bound = 1U << 6U;
inline constexpr std::uint16_t bound = polynomial_bound | transcription_bound | limit_bound;
inline constexpr std::uint16_t candidate = 1U << 7U;
}  // namespace check_target

// Every tolerance a check is judged by, by name.
enum class ToleranceName : std::uint8_t {
  s_max_rel,    // per method (method_tolerances.hpp), a grid's [tolerances.METHOD] overrides
  feasibility,  // per method, likewise
  end_velocity_rel,
  consistency_exact,
  consistency_optimizer_factor,
  bound_rounding,
  transcription_gap_factor,
  claim_rel,
  closed_form_vs_certified,
  certified_interval_width,
  judged_rounding_ulps,
};
inline constexpr std::size_t tolerance_name_count = 11;

struct ToleranceSpec {
  ToleranceName name;
  std::string_view key;    // as in summary.json and the tables
  bool per_method;         // a method's MethodTolerance field; else the constant below
  double value;            // the constant (0 if per method)
  std::string_view where;  // the header that holds it
  std::string_view meaning;
};

struct CheckSpec {
  CheckKind kind;
  std::string_view name;  // as written in results: summary.json, results.csv, JUnit
  std::uint16_t targets;  // check_target bits
  // The tolerances it is judged by (none for a verdict such as a status); at most two.
  std::array<std::optional<ToleranceName>, 2> tolerances;
  std::string_view tolerance_note;  // how they combine, where more than the names say it
  std::string_view meaning;         // one line
};

// The table, in CheckKind's order, and the tolerances, in ToleranceName's order.
std::span<const CheckSpec> check_table();
std::span<const ToleranceSpec> tolerance_table();

const CheckSpec& check_spec(CheckKind kind);
std::string_view check_name(CheckKind kind);
const ToleranceSpec& tolerance_spec(ToleranceName name);
// The entry of `checks` of that kind; nullptr if it has none.
const CheckSpec* find_check(std::span<const CheckSpec> checks, CheckKind kind);

// The targets a method is: its role (the bound role by its kind), plus candidate when it
// claims an s_max. An unknown method (results of another build) is none.
std::uint16_t targets_of(const std::string& method, bool claims);
bool applies_to(const CheckSpec& check, const std::string& method, bool claims);
// "reference, subject, optimizer", "bound (polynomial)", ...
std::string targets_text(std::uint16_t targets);

// "s_max_rel = per method", "bound_rounding = 1e-12", "2 x s_max_rel" ...: the tolerance
// column of the tables.
std::string tolerance_text(const CheckSpec& check);

// summary.json's "tolerances": every method's own, every constant by its key, and each check
// with its tolerances' keys.
Json tolerances_json(const ToleranceOverrides& overrides,
                     std::span<const CheckSpec> checks = check_table());

// `arcverify checks`: the table as Markdown (kind | applies to | tolerance | meaning), and as
// JSON.
std::string checks_markdown(std::span<const CheckSpec> checks = check_table());
Json checks_json(std::span<const CheckSpec> checks = check_table());

}  // namespace arcverify
