#pragma once
// The one glob dialect of ptvr: `--array 'temp_*'` (io/Series) and `ptvr bench --modes`
// and `--scenes` (bench/Modes) match names with it. It is the dialect of POSIX
// fnmatch() without flags (what --modes used before), in the C locale:
//   *       any run of characters, none included ('/' and a leading '.' are not special)
//   ?       any one character
//   [set]   one character of the set: characters, ranges (a-z, by byte value), classes
//           [:alnum:] [:alpha:] [:blank:] [:cntrl:] [:digit:] [:graph:] [:lower:]
//           [:print:] [:punct:] [:space:] [:upper:] [:xdigit:], and [.c.] or [=c=] for
//           the one character c. [!set] or [^set]: one character not in it. A ']' first
//           in the set, or a '-' first or last, stands for itself.
//   \c      the character c itself, inside a set too
// The pattern must match the whole text. Ill-formed pieces match nothing rather than
// throw: a trailing lone '\', an unknown class name, a [.xy.] of several characters. A
// '[' that no ']' closes is a literal '['.
//
// Written here instead of calling fnmatch() so that the dialect does not depend on the
// platform or the locale; tests/core/GlobTest.cpp checks it against fnmatch(). The two
// differ only where a range ends in a '[' that starts [:...:] or [=...=] ("[a-[:digit:]]"),
// which glibc's fnmatch reads one way while matching and another while skipping.
#include <string_view>

namespace ptvr {

bool globMatch(std::string_view pattern, std::string_view text);

// Whether `text` holds a character that makes it a glob (* ? [). A name without one is
// taken as it is, backslashes included.
bool hasGlobChars(std::string_view text);

}  // namespace ptvr
