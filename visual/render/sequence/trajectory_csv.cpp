#include "visual/render/sequence/trajectory_csv.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <numbers>
#include <optional>
#include <sstream>
#include <vector>

namespace bondsim::visual {
namespace {

struct Field {
  std::string_view text;  // trimmed
  std::size_t column;     // 1-based, of the trimmed text's first character
};

struct Line {
  std::string_view text;
  std::size_t number;  // 1-based
};

class Reporter {
 public:
  explicit Reporter(const std::string& file) : file_(file) {}
  [[noreturn]] void fail(std::size_t line, std::size_t column, const std::string& message) const {
    throw TrajectoryCsvError(file_, line, column, message);
  }

 private:
  const std::string& file_;
};

bool is_blank(char c) { return c == ' ' || c == '\t'; }

std::vector<Field> split(std::string_view line) {
  std::vector<Field> fields;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    const std::size_t end = comma == std::string_view::npos ? line.size() : comma;
    std::size_t a = start, b = end;
    while (a < b && is_blank(line[a])) ++a;
    while (b > a && is_blank(line[b - 1])) --b;
    fields.push_back(Field{line.substr(a, b - a), a + 1});
    if (comma == std::string_view::npos) return fields;
    start = comma + 1;
  }
}

// Lines that carry content, with their numbers; '\r' of CRLF files dropped.
std::vector<Line> content_lines(std::string_view text) {
  std::vector<Line> lines;
  std::size_t start = 0, number = 1;
  while (start <= text.size()) {
    const std::size_t newline = text.find('\n', start);
    const std::size_t end = newline == std::string_view::npos ? text.size() : newline;
    std::string_view line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    std::size_t first = 0;
    while (first < line.size() && is_blank(line[first])) ++first;
    if (first < line.size() && line[first] != '#') lines.push_back(Line{line, number});
    if (newline == std::string_view::npos) break;
    start = newline + 1;
    ++number;
  }
  return lines;
}

struct JointColumn {
  std::size_t field = 0;
  double scale = 1.0;  // to rad or mm
  std::string name;
};

// q<k>_<unit> with k >= 1 and a known unit; anything else is not a joint column.
std::optional<std::pair<std::size_t, std::string_view>> joint_column_name(std::string_view name) {
  if (name.size() < 2 || (name[0] != 'q' && name[0] != 'Q')) return std::nullopt;
  std::size_t k = 0;
  const auto [end, ec] = std::from_chars(name.data() + 1, name.data() + name.size(), k);
  if (ec != std::errc() || k == 0 || end == name.data() + name.size() || *end != '_') return std::nullopt;
  const std::string_view unit(end + 1, static_cast<std::size_t>(name.data() + name.size() - end - 1));
  if (unit != "rad" && unit != "deg" && unit != "mm") return std::nullopt;
  return std::pair{k, unit};
}

std::string listed(const std::vector<Field>& header) {
  std::string s;
  for (const Field& f : header) s += (s.empty() ? "" : ", ") + std::string(f.text);
  return s;
}

std::string expected_names(std::size_t k, JointType type) {
  const std::string q = "q" + std::to_string(k);
  return type == JointType::Revolute ? q + "_rad or " + q + "_deg" : q + "_mm";
}

std::optional<double> parse_number(std::string_view text) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

}  // namespace

Trajectory parse_trajectory_csv(std::string_view text, const std::string& file_name,
                                std::span<const JointType> joints) {
  const Reporter report(file_name);
  const std::vector<Line> lines = content_lines(text);
  if (lines.empty())
    report.fail(1, 1, "empty file, expected a header line such as t_s,q1_rad,...");

  const Line& header_line = lines.front();
  const std::vector<Field> header = split(header_line.text);
  std::optional<std::size_t> time_field;
  std::vector<std::optional<JointColumn>> columns(joints.size());
  for (std::size_t i = 0; i < header.size(); ++i) {
    const Field& f = header[i];
    if (f.text == "t_s") {
      if (time_field) report.fail(header_line.number, f.column, "a second t_s column, expected one");
      time_field = i;
      continue;
    }
    const auto joint = joint_column_name(f.text);
    if (!joint || joint->first > joints.size()) continue;  // not a column we use
    const auto [k, unit] = *joint;
    const JointType type = joints[k - 1];
    const bool fits = type == JointType::Revolute ? (unit == "rad" || unit == "deg") : unit == "mm";
    if (!fits)
      report.fail(header_line.number, f.column,
                  "column '" + std::string(f.text) + "' is in " + std::string(unit) + " but joint " +
                      std::to_string(k) + " is " + (type == JointType::Revolute ? "revolute" : "prismatic") +
                      ", expected " + expected_names(k, type));
    if (columns[k - 1])
      report.fail(header_line.number, f.column,
                  "a second column for joint " + std::to_string(k) + " ('" + std::string(f.text) +
                      "' after '" + columns[k - 1]->name + "'), expected one");
    columns[k - 1] = JointColumn{i, unit == "deg" ? std::numbers::pi / 180.0 : 1.0, std::string(f.text)};
  }
  if (!time_field)
    report.fail(header_line.number, 1, "no time column (found " + listed(header) + "), expected t_s");
  for (std::size_t k = 1; k <= joints.size(); ++k)
    if (!columns[k - 1])
      report.fail(header_line.number, 1,
                  "no column for joint " + std::to_string(k) + " (found " + listed(header) + "), expected " +
                      expected_names(k, joints[k - 1]));

  Trajectory trajectory;
  for (std::size_t l = 1; l < lines.size(); ++l) {
    const Line& line = lines[l];
    const std::vector<Field> fields = split(line.text);
    if (fields.size() != header.size()) {
      const std::size_t column = fields.size() > header.size() ? fields[header.size()].column : line.text.size() + 1;
      report.fail(line.number, column,
                  std::to_string(fields.size()) + " fields, expected " + std::to_string(header.size()) +
                      " as in the header");
    }
    const auto number = [&](std::size_t i, const std::string& what) {
      const auto value = parse_number(fields[i].text);
      if (!value)
        report.fail(line.number, fields[i].column,
                    "'" + std::string(fields[i].text) + "' is not a finite number, expected " + what);
      return *value;
    };
    const double t = number(*time_field, "the time t_s");
    if (!trajectory.times_s.empty() && t < trajectory.times_s.back()) {
      std::ostringstream message;
      message << "time " << t << " is before the previous row's " << trajectory.times_s.back()
              << ", expected non-decreasing times";
      report.fail(line.number, fields[*time_field].column, message.str());
    }
    std::vector<double> q(joints.size());
    for (std::size_t k = 0; k < joints.size(); ++k)
      q[k] = number(columns[k]->field, "the value of " + columns[k]->name) * columns[k]->scale;
    trajectory.times_s.push_back(t);
    trajectory.values.push_back(std::move(q));
  }
  if (trajectory.times_s.empty())
    report.fail(header_line.number + 1, 1, "no data rows, expected at least one row after the header");
  return trajectory;
}

Trajectory load_trajectory_csv(const std::filesystem::path& path, std::span<const JointType> joints) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw TrajectoryCsvError(path.string(), 1, 1, "cannot open the file, expected a readable CSV");
  std::ostringstream content;
  content << in.rdbuf();
  if (in.bad()) throw TrajectoryCsvError(path.string(), 1, 1, "read failed, expected a readable CSV");
  return parse_trajectory_csv(content.str(), path.string(), joints);
}

}  // namespace bondsim::visual
