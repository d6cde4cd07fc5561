#include "viewer/Script.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/Error.h"
#include "core/JoinNames.h"
#include "scene/IsoOptionText.h"
#include "scene/OptionParse.h"

namespace ptvr::viewer {

namespace {

std::vector<std::string> splitWords(const std::string& line) {
  std::vector<std::string> words;
  std::istringstream in(line);
  std::string w;
  while (in >> w) words.push_back(w);
  return words;
}

double number(const std::string& where, const std::string& verb, const std::string& word) {
  const std::optional<double> v = scene::finiteNumber(word);
  if (!v) throw Error(where + ": " + verb + ": '" + word + "' is not a finite number");
  return *v;
}

void expectArgs(const std::string& where, const std::vector<std::string>& w, std::size_t n,
                const std::string& usage) {
  if (w.size() != n + 1)
    throw Error(where + ": " + w[0] + " takes " + std::to_string(n) + " argument" +
                (n == 1 ? "" : "s") + ": " + usage);
}

}  // namespace

std::vector<std::string> scriptSetKeys(const RendererEntries& renderers) { return setKeys(renderers); }

std::vector<ScriptAction> parseScript(const std::string& text, const std::string& source,
                                      const RendererEntries& renderers) {
  std::vector<ScriptAction> actions;
  std::istringstream in(text);
  std::string line;
  int lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    const auto w = splitWords(line);
    if (w.empty() || w[0][0] == '#') continue;
    ScriptAction act;
    act.where = source + ":" + std::to_string(lineNo);
    const std::string& verb = w[0];
    using K = ScriptAction::Kind;
    if (verb == "orbit") {
      expectArgs(act.where, w, 2, "orbit DAZ DEL (degrees)");
      act.kind = K::Orbit;
      act.a = number(act.where, verb, w[1]);
      act.b = number(act.where, verb, w[2]);
    } else if (verb == "zoom") {
      expectArgs(act.where, w, 1, "zoom F (F > 0)");
      act.kind = K::Zoom;
      act.a = number(act.where, verb, w[1]);
      if (!(act.a > 0)) throw Error(act.where + ": zoom: the factor must be positive, got " + w[1]);
    } else if (verb == "pan") {
      expectArgs(act.where, w, 2, "pan DX DY (fractions of the view)");
      act.kind = K::Pan;
      act.a = number(act.where, verb, w[1]);
      act.b = number(act.where, verb, w[2]);
    } else if (verb == "reset") {
      expectArgs(act.where, w, 0, "reset");
      act.kind = K::Reset;
    } else if (verb == "set") {
      if (w.size() != 3)
        throw Error(act.where + ": set takes 2 arguments: set KEY VALUE (KEY: " +
                    joinNames(scriptSetKeys(renderers)) + ")");
      act.kind = K::Set;
      act.key = w[1];
      act.text = w[2];
      // Checked here, so that a typo fails before the window opens.
      try {
        checkSet(renderers, act.key, act.text);
        if (act.key == "opacity") act.a = parseOpacityScale(act.text);
      } catch (const Error& e) {
        throw Error(act.where + ": " + e.what());
      }
    } else if (verb == "wait-frames") {
      expectArgs(act.where, w, 1, "wait-frames N");
      act.kind = K::WaitFrames;
      act.a = number(act.where, verb, w[1]);
      if (act.a < 0 || act.a != std::floor(act.a) || act.a > 1e6)
        throw Error(act.where + ": wait-frames: N must be a whole number in 0..1000000, got " + w[1]);
    } else if (verb == "step" || verb == "play") {
      expectArgs(act.where, w, 1, verb == "step" ? "step K (a step of the series, 0-based)" : "play N (steps)");
      act.kind = verb == "step" ? K::Step : K::Play;
      act.a = number(act.where, verb, w[1]);
      if (act.a < 0 || act.a != std::floor(act.a) || act.a > 1e9)
        throw Error(act.where + ": " + verb + ": " + (verb == "step" ? "K" : "N") +
                    " must be a whole number in 0..1000000000, got " + w[1]);
    } else if (verb == "screenshot" || verb == "window-shot") {
      expectArgs(act.where, w, 1, verb + " PATH");
      act.kind = verb == "screenshot" ? K::Screenshot : K::WindowShot;
      act.text = w[1];
    } else if (verb == "tf") {
      act.kind = K::Tf;
      try {
        act.tf = parseTfEdit(std::vector<std::string>(w.begin() + 1, w.end()));
      } catch (const Error& e) {
        throw Error(act.where + ": " + e.what());
      }
    } else if (verb == "camera-out") {
      expectArgs(act.where, w, 0, "camera-out");
      act.kind = K::CameraOut;
    } else if (verb == "quit") {
      expectArgs(act.where, w, 0, "quit");
      act.kind = K::Quit;
    } else {
      throw Error(act.where + ": unknown action '" + verb +
                  "'; valid: orbit, zoom, pan, reset, set, tf, step, play, wait-frames, screenshot, "
                  "window-shot, camera-out, quit");
    }
    actions.push_back(std::move(act));
  }
  return actions;
}

std::vector<ScriptAction> readScript(const std::string& path, const RendererEntries& renderers) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("readScript: " + path + ": cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  return parseScript(text.str(), path, renderers);
}

}  // namespace ptvr::viewer
