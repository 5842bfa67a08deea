#include "tests/bad-inputs/catalogue.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

namespace skinview::testing {
namespace {

using Json = nlohmann::json;

const std::set<std::string> kKnownFields = {"name", "group", "about", "args", "env", "exit", "stderr", "timeout"};

bool isTestName(const std::string& name) {
  if (name.empty()) return false;
  for (char c : name) {
    if (std::isalnum(static_cast<unsigned char>(c)) == 0 && c != '_') return false;
  }
  return true;
}

std::string joined(const std::set<std::string>& words) {
  std::string s;
  for (const std::string& w : words) s += (s.empty() ? "" : ", ") + w;
  return s;
}

// An array of non-empty strings (non-empty itself unless `mayBeEmpty`), into
// `out`; otherwise a problem.
void readStrings(const Json& entry, const char* field, bool mayBeEmpty, std::vector<std::string>& out,
                 std::vector<std::string>& problems) {
  if (!entry.contains(field)) {
    problems.push_back(std::string("missing field \"") + field + "\"");
    return;
  }
  const Json& value = entry.at(field);
  if (!value.is_array() || (value.empty() && !mayBeEmpty)) {
    problems.push_back(std::string("\"") + field + "\" must be " + (mayBeEmpty ? "an" : "a non-empty") +
                       " array of strings");
    return;
  }
  for (const Json& item : value) {
    if (!item.is_string() || item.get<std::string>().empty()) {
      problems.push_back(std::string("\"") + field + "\" holds " + item.dump() + ", not a non-empty string");
      continue;
    }
    out.push_back(item.get<std::string>());
  }
}

BadInputCase readCase(const Json& entry, size_t index) {
  BadInputCase c;
  c.name = "entry_" + std::to_string(index);  // until the entry names itself
  if (!entry.is_object()) {
    c.problems.push_back("the entry is " + std::string(entry.type_name()) + ", not an object");
    return c;
  }
  for (const auto& [key, value] : entry.items()) {
    if (!kKnownFields.count(key)) c.problems.push_back("unknown field \"" + key + "\" (fields: " + joined(kKnownFields) + ")");
  }

  if (!entry.contains("name")) {
    c.problems.push_back("missing field \"name\"");
  } else if (!entry.at("name").is_string() || !isTestName(entry.at("name").get<std::string>())) {
    c.problems.push_back("\"name\" " + entry.at("name").dump() + " is not letters, digits and '_'");
  } else {
    c.name = entry.at("name").get<std::string>();
  }

  const std::vector<std::string>& groups = catalogueGroups();
  if (!entry.contains("group")) {
    c.problems.push_back("missing field \"group\"");
  } else if (!entry.at("group").is_string() ||
             std::find(groups.begin(), groups.end(), entry.at("group").get<std::string>()) == groups.end()) {
    c.problems.push_back("\"group\" " + entry.at("group").dump() + " is not one of " +
                         joined(std::set<std::string>(groups.begin(), groups.end())));
  } else {
    c.group = entry.at("group").get<std::string>();
  }

  if (entry.contains("about")) {
    if (entry.at("about").is_string()) {
      c.about = entry.at("about").get<std::string>();
    } else {
      c.problems.push_back("\"about\" must be a string");
    }
  }

  readStrings(entry, "args", /*mayBeEmpty=*/true, c.args, c.problems);  // [] is `skinview` alone
  readStrings(entry, "stderr", /*mayBeEmpty=*/false, c.stderrFragments, c.problems);

  if (entry.contains("env")) {
    const Json& env = entry.at("env");
    if (!env.is_object()) {
      c.problems.push_back("\"env\" must be an object of NAME: \"value\" or NAME: null (unset)");
    } else {
      for (const auto& [key, value] : env.items()) {
        if (value.is_null()) {
          c.environment[key] = std::nullopt;
        } else if (value.is_string() && !value.get<std::string>().empty()) {
          c.environment[key] = value.get<std::string>();
        } else {
          // runProcess cannot set an empty value (empty means unset there).
          c.problems.push_back("\"env\"." + key + " is " + value.dump() + ": give a non-empty string, or null to unset");
        }
      }
    }
  }

  if (!entry.contains("exit")) {
    c.problems.push_back("missing field \"exit\"");
  } else if (!entry.at("exit").is_number_integer() || entry.at("exit").get<int64_t>() < 1 ||
             entry.at("exit").get<int64_t>() > 127) {
    // 0 is success, which a bad input never is; 128 and up are signals.
    c.problems.push_back("\"exit\" " + entry.at("exit").dump() + " is not an exit status from 1 to 127");
  } else {
    c.exitCode = entry.at("exit").get<int>();
  }

  if (entry.contains("timeout")) {
    const Json& t = entry.at("timeout");
    // runProcess stops the child at 120 s; a limit must be below that to mean anything.
    if (!t.is_number() || !(t.get<double>() > 0.0 && t.get<double>() <= 100.0)) {
      c.problems.push_back("\"timeout\" " + t.dump() + " is not a number of seconds from 0 to 100");
    } else {
      c.timeLimitSeconds = t.get<double>();
    }
  }
  return c;
}

void replaceAll(std::string& text, const std::string& from, const std::string& to) {
  for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
}

}  // namespace

Catalogue readCatalogue(const std::string& manifestPath, const std::string& inputsFolder) {
  Catalogue catalogue;
  catalogue.manifestPath = manifestPath;
  catalogue.inputsFolder = inputsFolder;
  std::ifstream in(manifestPath, std::ios::binary);
  Json doc;
  if (!in) {
    catalogue.problems.push_back(manifestPath + ": cannot be opened");
  } else {
    std::stringstream text;
    text << in.rdbuf();
    doc = Json::parse(text.str(), nullptr, /*allow_exceptions=*/false);
    if (doc.is_discarded()) {
      catalogue.problems.push_back(manifestPath + ": not valid JSON (check it with `python3 -m json.tool`)");
    } else if (!doc.is_object() || !doc.contains("cases") || !doc.at("cases").is_array()) {
      catalogue.problems.push_back(manifestPath + ": expected an object {\"cases\": [...]}");
    }
  }
  if (!catalogue.problems.empty()) {
    BadInputCase broken;
    broken.name = "manifest";
    broken.problems = catalogue.problems;
    catalogue.cases.push_back(broken);
    return catalogue;
  }

  std::set<std::string> names;
  const Json& cases = doc.at("cases");
  for (size_t i = 0; i < cases.size(); ++i) {
    BadInputCase c = readCase(cases[i], i);
    if (!names.insert(c.name).second) {
      // gtest refuses two tests of one name; keep both, failing the second.
      c.problems.push_back("the name \"" + c.name + "\" is used by an earlier case");
      c.name += "_duplicate_entry_" + std::to_string(i);
      names.insert(c.name);
    }
    for (const std::string& problem : c.problems) {
      catalogue.problems.push_back("cases[" + std::to_string(i) + "] (" + c.name + "): " + problem);
    }
    catalogue.cases.push_back(std::move(c));
  }
  return catalogue;
}

const Catalogue& sourceCatalogue() {
  static const Catalogue catalogue = readCatalogue(SKINVIEW_SOURCE_DIR "/tests/bad-inputs/cases.json",
                                                   SKINVIEW_SOURCE_DIR "/tests/bad-inputs");
  return catalogue;
}

std::string expandPlaceholders(const std::string& text, const std::string& inputsFolder,
                               const std::string& outputFolder) {
  std::string expanded = text;
  replaceAll(expanded, kInputsPlaceholder, inputsFolder);
  replaceAll(expanded, kOutputPlaceholder, outputFolder);
  return expanded;
}

std::vector<std::string> referencedInputs(const BadInputCase& c, const std::string& inputsFolder) {
  std::vector<std::string> texts = c.args;
  for (const auto& [name, value] : c.environment) {
    if (value) texts.push_back(*value);
  }
  const std::string marker = std::string(kInputsPlaceholder) + "/";
  std::vector<std::string> inputs;
  for (const std::string& text : texts) {
    // A reference runs from the marker to the end of the argument
    // ("--shader={in}/shaders/x.vsh" names shaders/x.vsh).
    const size_t at = text.find(marker);
    if (at != std::string::npos) inputs.push_back(inputsFolder + "/" + text.substr(at + marker.size()));
  }
  return inputs;
}

}  // namespace skinview::testing
