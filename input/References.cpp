#include "input/References.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/Error.h"
#include "core/Units.h"
#include "injury/CurveFile.h"
#include "input/Embedded.h"
#include "input/InputFile.h"

namespace legsim {

std::string scenarioDataText(const TomlReader& t, const std::string& key, const std::string& name) {
  std::filesystem::path p(name);
  if (p.is_relative()) p = std::filesystem::path(t.file()).parent_path() / p;
  try {
    if (auto text = readInputFile(p.string(), "data file")) return *text;
  } catch (const InputError& e) {
    t.fail(key, e.what());
  }
  for (const auto& f : embeddedFiles())
    if (name == f.path) return f.text;
  t.fail(key, "cannot read '" + name +
                  "' (a path relative to the scenario's directory, or a shipped data file)");
}

namespace {

std::vector<ChannelSpec> modelChannels(const Model& m) {
  std::vector<ChannelSpec> specs;
  for (const auto& e : m.elements) e->listChannels(specs);
  for (const auto& p : m.probes) p->listChannels(specs);
  return specs;
}

}  // namespace

void readReferences(const TomlReader& root, Model& m) {
  const auto entries = root.arrayOfTables("references");
  if (entries.empty()) return;
  const std::vector<ChannelSpec> channels = modelChannels(m);
  for (const auto& t : entries) {
    ReferenceSpec r;
    r.channel = t.string("channel");
    r.file = t.string("file");
    r.source = t.string("source");
    r.cfc = t.integer("cfc", 0);
    if (r.cfc != 0 && r.cfc != 60 && r.cfc != 180 && r.cfc != 600 && r.cfc != 1000)
      t.fail("cfc", "expected a SAE J211 class 60, 180, 600 or 1000 (or 0: none), got " +
                        std::to_string(r.cfc));
    const ChannelSpec* spec = nullptr;
    for (const auto& c : channels)
      if (c.name == r.channel) spec = &c;
    if (!spec)
      t.fail("channel", "\"" + r.channel +
                            "\" is not a channel of the model's elements or probes (see the "
                            "header of channels.csv)");
    r.text = scenarioDataText(t, "file", r.file);
    ReferenceFile ref;
    try {
      ref = parseReference(r.text, r.file);
    } catch (const InputError& e) {
      t.fail("file", e.what());
    }
    Dimension d = parseUnit(spec->unit).dimension;
    if (!(d == ref.dimension))
      t.fail("file", r.file + " holds " + ref.dimension.describe() + ", channel " + r.channel +
                         " is " + d.describe());
    m.references.push_back(std::move(r));
  }
}

}  // namespace legsim
