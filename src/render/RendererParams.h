#pragma once
// The parameters a renderer takes through RendererOptions::params, declared once by the
// renderer beside its parser (e.g. hapt/HaptParams.h) and handed to RendererRegistry at
// registration. Every front end works from that one declaration: the CLI makes one
// `--KEY` option per declared key (its help from the description, values and default),
// `ptvr bench` measures every value of every key, the viewer offers a combo per key, and
// RendererRegistry::create() refuses keys and values nobody declared. So adding a value
// touches the declaration and the one line of the parser that maps it, nothing else.
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace ptvr {

struct RendererParam {
  std::string key;                  // "interp": `--interp`, the bench's "interp=" axis
  std::vector<std::string> values;  // every valid value, in the order help and bench list them
  std::string defaultValue;         // what the renderer does when the key is not given
  std::string description;          // one line, for --help and the viewer
};
using RendererParams = std::vector<RendererParam>;

// Values given by key, as in RendererOptions::params.
using ParamValues = std::map<std::string, std::string>;

// The declared parameter called `key`, or nullptr.
const RendererParam* findParam(const RendererParams& declared, std::string_view key);

// The declared keys, in declaration order (for "valid: ..." lists and menus).
std::vector<std::string> paramKeys(const RendererParams& declared);

// Throws Error unless every key of `given` is declared and its value is one of that
// key's values. The message names the option (`--KEY`), the renderer and the valid keys
// or values, e.g. "--cull: unknown value 'maybe'; valid: on, off (renderer 'hapt')".
void checkParams(const std::string& renderer, const RendererParams& declared, const ParamValues& given);

// The value in effect for `key`: the given one, else the declared default. Throws Error
// (listing the valid keys) when `key` is not declared.
const std::string& paramValue(const std::string& renderer, const RendererParams& declared,
                              const ParamValues& given, std::string_view key);

// Throws Error when a declaration cannot work in every front end: a key that is not a
// usable option name ([a-z][a-z0-9-]*) or is declared twice, no values, an empty or
// repeated value or one holding a character mode names and lists use (whitespace , / =),
// a default that is not among the values, or no description. RendererRegistry::add()
// calls it, so a bad declaration fails at start-up rather than in one front end.
void checkDeclaration(const std::string& renderer, const RendererParams& declared);

}  // namespace ptvr
