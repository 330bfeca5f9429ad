#include "results_csv.hpp"

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "arcverify/results/result_fields.hpp"

namespace arcverify::reports {
namespace {

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char ch : s) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return out + "\"";
}

void write_row(std::ostream& csv, const ResultRow& row, const RowErrors& e,
               const ReproduceContext& reproduce) {
  const auto& r = row.result;
  csv << csv_field(row.case_id) << ',' << row.problem.n << ',' << number_text(row.problem.tf) << ','
      << number_text(row.problem.phi) << ',' << number_text(row.problem.c) << ','
      << number_text(kappa(row.problem)) << ',' << r.method << ',' << to_string(r.status) << ','
      << number_text(r.lambda1) << ',' << number_text(r.lambda2) << ',' << number_text(r.s_max)
      << ',' << number_text(r.max_accel_ratio) << ',' << number_text(r.max_accel_at) << ','
      << number_text(r.end_velocity) << ','
      << (r.active_bound == ActiveBound::unknown ? "" : std::string(to_string(r.active_bound)))
      << ',' << r.iterations << ',' << r.evaluations << ',' << number_text(r.wall_time_s) << ','
      << number_text(e.s_max_rel) << ',' << number_text(e.lambda1_rel) << ','
      << number_text(e.lambda2_rel) << ',' << number_text(e.violation) << ',' << e.flags << ','
      << e.new_flags << ',' << csv_field(r.message) << ','
      << csv_field(e.flags > 0 ? reproduce_command(row.problem, r.method, reproduce) : "") << '\n';
}

}  // namespace

// Whole or absent, like the other documents (atomic_file.hpp), but streamed: it is the one
// document that grows with the results, a line each.
void write_results_csv(const std::string& path, const Comparison& cmp,
                       const ReproduceContext& reproduce) {
  const std::string partial = path + ".tmp";
  {
    std::ofstream csv(partial, std::ios::trunc);
    csv << "case_id,n,tf,phi,c,kappa,method,status,lambda1,lambda2,s_max,max_accel_ratio,"
           "max_accel_at,end_velocity,active_bound,iterations,evaluations,wall_time_s,"
           "s_max_rel_error,lambda1_rel_error,lambda2_rel_error,violation,flags,new_flags,"
           "message,reproduce\n";
    for (const auto& row : cmp.rows) {
      write_row(csv, row, row.errors, reproduce);
      if (!csv) break;
    }
    csv.flush();
    if (!csv) {
      std::error_code ignored;
      std::filesystem::remove(partial, ignored);
      throw std::runtime_error("cannot write " + path);
    }
  }
  std::error_code error, ignored;
  std::filesystem::rename(partial, path, error);
  if (error) {
    std::filesystem::remove(partial, ignored);
    throw std::runtime_error("cannot write " + path + ": " + error.message());
  }
}

}  // namespace arcverify::reports
