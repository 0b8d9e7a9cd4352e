#pragma once
// Parameters a plug-in declares (Drake's DeclareNumericParameter): a controller family or a
// plant names its constants once — key, default, range, unit, meaning — and the scenario schema
// (reading, writing, unknown-key suggestions, `--set`, a sweep's `vary:` keys, Python's
// Scenario.get/set), the range checks of validation and docs/scenario-format.md's tables
// (`platoon parameters --markdown`) all come from that declaration. Nothing generic lists a
// plug-in's constants.
//
// A block's keys sit in a section of the scenario file (`controller`, `plant`, `observer`, ...)
// and in a group of their own (`controller.cacc.k_p`) or directly in the section
// (`controller.K1`, `plant.tau`: the keys scenario files have always used). Two plug-ins may
// share a block (`cacc` and `acc` return the same array); two blocks may not declare one path
// (declared_parameters() refuses it), nor a key or group the section already has
// (io's schema refuses that when it first reads or writes a scenario).
#include <array>
#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace platoon::core {

// matrix: a list of rows of numbers ([[0, 1], [-2, 3]]), whose size the plug-in checks
// (validation_errors); lo, hi bound every entry, and the default is the empty matrix.
enum class ParameterKind : std::uint8_t { number, integer, pair, matrix };

// A matrix parameter's value (plant.lti.A): rows × cols entries, row by row; 0 × 0 when the
// scenario does not give it.
struct Matrix {
  // What a scenario may give: more is refused by name when read (the largest built-in use is
  // an lti gain matrix, N × 3(N + 1) for an N-vehicle platoon).
  static constexpr int kMaxRows = 256, kMaxCols = 1024;
  int rows = 0, cols = 0;
  std::vector<double> entries;  // rows × cols, row-major

  bool empty() const noexcept { return rows == 0; }
  double operator()(int r, int c) const noexcept {
    return entries[static_cast<std::size_t>(r) * static_cast<std::size_t>(cols) +
                   static_cast<std::size_t>(c)];
  }
  // Bit for bit, so that a matrix holding a NaN equals itself (as ParameterValues compares).
  bool operator==(const Matrix& o) const noexcept;
};

struct Parameter {
  std::string_view key;  // within its block: "k_p", "K1"
  ParameterKind kind = ParameterKind::number;
  std::array<double, 2> default_value{};  // a pair's [x, y]; a number's in [0]
  double lo = 0.0, hi = 0.0;              // the allowed range, each end open or closed
  bool lo_open = false, hi_open = false;
  std::string_view unit;     // as the messages and the docs show it ("1/s^2", "s"; "" none)
  std::string_view meaning;  // one line, for the docs' table
};

struct ParameterBlock {
  std::string_view
      section;  // "controller", "plant", "observer" or "trigger" (io's schema visits these)
  std::string_view group;  // "cacc" (controller.cacc.k_p), or "" (controller.K1)
  std::span<const Parameter> parameters;
  // The YAML path of one of its parameters: "controller.cacc.k_p".
  std::string path(const Parameter& p) const;
};

// A declared parameter found by its path, with the block it belongs to.
struct DeclaredParameter {
  const ParameterBlock* block = nullptr;
  const Parameter* parameter = nullptr;
  std::string path;
  std::string owners;  // the plug-ins that declare it ("controller.family cacc, acc")
};

// Every block of every registered family, plant and trigger policy, in registry order (families,
// then plants, then policies),
// a block shared by several plug-ins (one object) once.
// @throws std::logic_error when two blocks declare one path.
const std::vector<DeclaredParameter>& declared_parameters();
// nullptr when no plug-in declares `path`. @throws as declared_parameters().
const DeclaredParameter* find_parameter(std::string_view path);

// The values a scenario gives the declared parameters, by path. A path never set reads as its
// declared default, and two sets of values are equal when every declared parameter reads the
// same (so a scenario built in code and the same one read from a file compare equal).
class ParameterValues {
 public:
  // The value of a declared number or integer (the declared default when not set).
  // @throws std::logic_error for a path no plug-in declares: a programming error.
  double number(std::string_view path) const;
  std::array<double, 2> pair(std::string_view path) const;
  // A declared matrix (empty when not set). @throws std::logic_error as number().
  const Matrix& matrix(std::string_view path) const;
  void set(std::string_view path, double value) { set(path, std::array<double, 2>{value, 0.0}); }
  void set(std::string_view path, std::array<double, 2> value);
  void set_matrix(std::string_view path, Matrix value);
  // The stored value of a declared parameter, its default inserted first: what the schema's
  // visitors read into and write from (io/src/yaml_schema.hpp).
  std::array<double, 2>& slot(const DeclaredParameter& d);
  Matrix& matrix_slot(const DeclaredParameter& d);
  // Whether `d` reads as its declared default (a matrix: empty).
  bool is_default(const DeclaredParameter& d) const;
  bool operator==(const ParameterValues& o) const;

 private:
  std::map<std::string, std::array<double, 2>, std::less<>> values_;
  std::map<std::string, Matrix, std::less<>> matrices_;
};

// "must be in (0, 1000]" and the like: the range check of every declared parameter, each
// message "path: must be in [lo, hi] unit, got v" as validation writes it.
void check_declared_parameters(const ParameterValues& values, std::vector<std::string>& errors);
// The same check of one value (a fault entry's field, core/fault_model.hpp) at `path`.
void check_parameter_value(const std::string& path, const Parameter& p, std::array<double, 2> v,
                           std::vector<std::string>& errors);
// Every entry of a matrix: "path[r][c]: must be ..., got v" (the first 20 bad entries).
void check_matrix_value(const std::string& path, const Parameter& p, const Matrix& m,
                        std::vector<std::string>& errors);

}  // namespace platoon::core
