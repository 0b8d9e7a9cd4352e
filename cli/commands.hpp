#pragma once
#include <string>
#include <vector>

#include "platoon/rt_executor/pacer.hpp"

namespace platoon::cli {

struct RunOptions {
  std::string scenario = "linear";
  std::string out;
  std::vector<std::string> overrides;
  std::vector<std::string> compare;
  bool plot = false;
  bool quiet = false;
  bool yes = false;              // --yes: run even when the estimate is long
  rt::RealtimeOptions realtime;  // --realtime, --rt-priority, --mlock, --cpu, --spin-us
};
struct ShowOptions {
  std::string scenario = "linear";
  std::vector<std::string> overrides;
};
struct VerifyOptions {
  std::string scenario = "linear";
  std::vector<std::string> overrides;
  std::string policy;
  std::string json;
  int random = 0;
  std::string vehicles = "2..12";
  unsigned long long seed = 1;
  double duration = 10.0;
  std::string out;
  bool trend = false;
  bool frequency_sweep = false;  // C7-frequency
  std::vector<double> omegas;
  bool certify = false;       // certified ranges beside the run's (docs/certification.md)
  double certify_step = 0.0;  // set to proofs::kDefaultCertifyStep by main
  int jobs = 1;
  bool resume = false;  // --random: continue an interrupted sweep
  bool quiet = false;   // -q: only the last line (the verdict and where verify.json went)
  bool yes = false;     // --yes: run even when the estimate is long
};

struct SweepOptions {
  std::string spec;
  std::string out;  // default out/<spec name>
  int jobs = 1;
  bool resume = false;
  long long case_index = -1;  // --case K
  std::string report;         // --report DIR
  bool quiet = false;
};

struct FalsifyOptions {
  std::string spec;
  std::string out;  // default out/<spec name>
  int jobs = 1;
  bool resume = false;
  bool quiet = false;
};

struct CertifyOptions {
  std::string spec;
  std::string json;  // --json FILE: certify.json
};

int cmd_run(const RunOptions& o);
int cmd_sweep(const SweepOptions& o);
int cmd_falsify(const FalsifyOptions& o);
int cmd_certify(const CertifyOptions& o);
int cmd_show_config(const ShowOptions& o);
int cmd_scenarios();
// Every parameter the registered families and plants declare (core/parameters.hpp); markdown:
// the table docs/scenario-format.md carries.
int cmd_parameters(bool markdown);
// Every registered fault model with its fields (cli/faults.cpp).
enum class FaultsFormat { text, markdown, json };
int cmd_faults(FaultsFormat format);
int cmd_plot(const std::string& dir);
int cmd_verify(const VerifyOptions& o);

}  // namespace platoon::cli
