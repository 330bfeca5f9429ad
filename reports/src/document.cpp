#include "document.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace arcverify::reports {
namespace {

std::string md_cell(const std::string& s) {
  std::string out;
  for (char ch : s) {
    if (ch == '|')
      out += "\\|";
    else if (ch == '\n')
      out += ' ';
    else
      out += ch;
  }
  return out;
}

// **bold** and `code` in paragraphs, escaped for XHTML.
std::string inline_html(const std::string& text) {
  std::string out;
  bool bold = false, code = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (!code && text.compare(i, 2, "**") == 0) {
      out += bold ? "</strong>" : "<strong>";
      bold = !bold;
      ++i;
    } else if (text[i] == '`') {
      out += code ? "</code>" : "<code>";
      code = !code;
    } else {
      out += escape_xml(std::string(1, text[i]));
    }
  }
  if (code) out += "</code>";
  if (bold) out += "</strong>";
  return out;
}

const char* const kStyle = R"(
body { font-family: Helvetica, Arial, sans-serif; margin: 2em auto; max-width: 1250px; color: #222; }
h1 { border-bottom: 2px solid #444; } h2 { border-bottom: 1px solid #bbb; margin-top: 2em; }
table { border-collapse: collapse; margin: 1em 0; font-size: 13px; }
th, td { border: 1px solid #ccc; padding: 3px 8px; text-align: left; vertical-align: top; }
th { background: #f0f0f0; } tr:nth-child(even) td { background: #fafafa; }
code, pre { font-family: Menlo, Consolas, monospace; font-size: 12px; background: #f5f5f5; }
pre { padding: 0.8em; overflow-x: auto; } figure { margin: 1em 0; } figcaption { color: #555; }
.verdict { font-size: 1.3em; padding: 0.5em; border: 2px solid #888; }
)";

}  // namespace

std::string escape_xml(const std::string& text) {
  std::string out;
  for (char ch : text) {
    switch (ch) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += ch;
    }
  }
  return out;
}

std::string to_markdown(const Document& d) {
  std::ostringstream out;
  out << "# " << d.title << "\n\n";
  for (const auto& b : d.blocks) {
    switch (b.kind) {
      case Block::Kind::heading:
        out << std::string(b.level, '#') << ' ' << b.text << "\n\n";
        break;
      case Block::Kind::paragraph:
        out << b.text << "\n\n";
        break;
      case Block::Kind::preformatted:
        out << "```\n" << b.text << "\n```\n\n";
        break;
      case Block::Kind::plot:
        out << "*Plot: " << b.plot.title << "* — inline in " << d.html_name << " (#" << b.plot.id
            << "). " << b.plot.caption << "\n\n";
        break;
      case Block::Kind::table:
        out << '|';
        for (const auto& h : b.table.header) out << ' ' << md_cell(h) << " |";
        out << "\n|";
        for (std::size_t i = 0; i < b.table.header.size(); ++i) out << " --- |";
        out << '\n';
        for (const auto& row : b.table.rows) {
          out << '|';
          for (const auto& c : row) out << ' ' << md_cell(c) << " |";
          out << '\n';
        }
        out << '\n';
        break;
    }
  }
  return out.str();
}

std::string to_html(const Document& d) {
  std::ostringstream out;
  out << "<!DOCTYPE html>\n<html xmlns=\"http://www.w3.org/1999/xhtml\" lang=\"en\">\n<head>\n"
         "<meta charset=\"utf-8\"/>\n<title>"
      << escape_xml(d.title) << "</title>\n<style>" << kStyle << "</style>\n</head>\n<body>\n<h1>"
      << escape_xml(d.title) << "</h1>\n";
  bool first_paragraph = true;
  for (const auto& b : d.blocks) {
    switch (b.kind) {
      case Block::Kind::heading:
        out << "<h" << b.level << ">" << escape_xml(b.text) << "</h" << b.level << ">\n";
        break;
      case Block::Kind::paragraph:
        out << (first_paragraph ? "<p class=\"verdict\">" : "<p>") << inline_html(b.text)
            << "</p>\n";
        first_paragraph = false;
        break;
      case Block::Kind::preformatted:
        out << "<pre>" << escape_xml(b.text) << "</pre>\n";
        break;
      case Block::Kind::plot:
        out << "<figure id=\"" << escape_xml(b.plot.id) << "\">\n"
            << b.plot.svg << "\n<figcaption>" << escape_xml(b.plot.title) << ". "
            << escape_xml(b.plot.caption) << "</figcaption>\n</figure>\n";
        break;
      case Block::Kind::table:
        out << "<table>\n<tr>";
        for (const auto& h : b.table.header) out << "<th>" << escape_xml(h) << "</th>";
        out << "</tr>\n";
        for (const auto& row : b.table.rows) {
          out << "<tr>";
          for (const auto& c : row) out << "<td>" << escape_xml(c) << "</td>";
          out << "</tr>\n";
        }
        out << "</table>\n";
        break;
    }
  }
  out << "</body>\n</html>\n";
  return out.str();
}

}  // namespace arcverify::reports
