#include "platoon/io/yaml_document.hpp"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>

#include <set>
#include <sstream>

#include "platoon/core/error.hpp"

namespace platoon::io {

using core::InputError;

namespace {

// yaml-cpp reads a stray ',' outside a flow collection as an endless series of
// empty documents without consuming it: YAML::LoadAll never returns (it filled 2 GB within a
// minute on a 75-byte file the fuzzer found, fuzz/regressions/scenario/stray-comma.yaml), and
// YAML::Load silently drops everything after it. So a bounded parse asks whether a second
// document starts, before the one document is loaded.
struct DocumentStarts final : YAML::EventHandler {
  YAML::Mark last;
  void OnDocumentStart(const YAML::Mark& m) override { last = m; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};
bool has_second_document(const std::string& text, YAML::Mark& second) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentStarts starts;
  if (!parser.HandleNextDocument(starts)) return false;
  if (!parser.HandleNextDocument(starts)) return false;
  second = starts.last;
  return true;
}

std::string at(const std::string& origin, const YAML::Mark& m) {
  return origin + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

// Every mapping below `n`, each key once (iteratively: a deeply nested file must not exhaust
// the stack). An alias is walked each time it is used, so a few lines of nested aliases would
// take exponential time: past 10^6 nodes visited the file is refused (a 1 MiB scenario file
// holds far fewer).
void refuse_duplicate_keys(const YAML::Node& root, const std::string& origin) {
  constexpr std::size_t kMaxNodes = 1000000;
  std::size_t visited = 0;
  std::vector<std::pair<YAML::Node, std::string>> todo = {{root, ""}};
  while (!todo.empty()) {
    if (++visited > kMaxNodes)
      throw InputError(origin,
                       "more than 10^6 YAML nodes once its aliases are expanded; a "
                       "scenario or spec is far smaller");
    const auto [n, path] = todo.back();
    todo.pop_back();
    if (n.IsSequence()) {
      for (std::size_t i = 0; i < n.size(); ++i)
        todo.emplace_back(n[i], path + "[" + std::to_string(i) + "]");
    } else if (n.IsMap()) {
      std::set<std::string> seen;
      for (auto it = n.begin(); it != n.end(); ++it) {
        const std::string key = it->first.IsScalar() ? it->first.Scalar() : "";
        const std::string here = path.empty() ? key : path + "." + key;
        if (!key.empty() && !seen.insert(key).second)
          throw InputError(at(origin, it->first.Mark()),
                           "the key '" + here + "' appears twice; a key may appear once");
        todo.emplace_back(it->second, here);
      }
    }
  }
}

}  // namespace

YAML::Node load_one_document(const std::string& text, const std::string& origin,
                             const std::string& what) {
  YAML::Node doc;
  try {
    YAML::Mark second;
    if (has_second_document(text, second))
      throw InputError(at(origin, second),
                       "a second YAML document starts here (documents are separated by ---, and "
                       "a stray ',' outside [...] or {...} starts one too); " +
                           what + " holds one");
    doc = YAML::Load(text);
  } catch (const YAML::DeepRecursion& e) {
    // yaml-cpp words its depth limit as "bad file".
    throw InputError(at(origin, e.mark),
                     "malformed YAML: nested more than " + std::to_string(e.depth() - 1) +
                         " levels deep (yaml-cpp's limit); " + what + " needs a handful");
  } catch (const YAML::ParserException& e) {
    throw InputError(at(origin, e.mark), "malformed YAML: " + e.msg);
  }
  refuse_duplicate_keys(doc, origin);
  return doc;
}

}  // namespace platoon::io
