#pragma once
// What the HTML pages (the reproduction page, the design page) share: escaping, figures and
// the style sheet.
#include <string>

namespace granudamp {

inline std::string escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

inline std::string image(const std::string& path, const std::string& alt) {
  return "<figure><img src=\"" + escaped(path) + "\" alt=\"" + escaped(alt) + "\"></figure>";
}

inline constexpr const char* kPageStyle = R"(
body { font-family: "DejaVu Sans", sans-serif; max-width: 1100px; margin: 0 auto; padding: 1em;
       color: #222; }
h1 { font-size: 1.6em; } h2 { font-size: 1.25em; margin-top: 2em; border-bottom: 1px solid #ccc; }
.caption { font-style: italic; }
table { border-collapse: collapse; margin: 0.5em 0; table-layout: fixed; width: 100%; }
th, td { border: 1px solid #ddd; padding: 0.25em 0.5em; text-align: left; vertical-align: top;
         overflow-wrap: anywhere; font-size: 0.85em; }
th { background: #f4f4f4; width: 22%; }
img { max-width: 100%; height: auto; border: 1px solid #eee; }
figure { margin: 0.5em 0; }
.PASS { color: #fff; background: #2a7f2a; padding: 0 0.4em; font-weight: bold; }
.FAIL { color: #fff; background: #b22222; padding: 0 0.4em; font-weight: bold; }
.UNDECIDED { color: #000; background: #f0c040; padding: 0 0.4em; font-weight: bold; }
.notrun { color: #555; background: #e4e4e4; padding: 0 0.4em; }
)";

}  // namespace granudamp
