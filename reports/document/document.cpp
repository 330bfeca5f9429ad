#include "document.hpp"

#include <fmt/format.h>

#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <utility>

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

// Every heading's id, in order: "sec-" and its text as an anchor, "-2", "-3"... when repeated.
std::vector<std::string> heading_ids(const Document& d) {
  std::vector<std::string> ids;
  std::map<std::string, int> seen;
  for (const auto& b : d.blocks) {
    if (b.kind != Block::Kind::heading) continue;
    std::string id = anchor_id("sec-", b.text);
    const int n = ++seen[id];
    if (n > 1) {
      id += '-';
      id += std::to_string(n);
    }
    ids.push_back(id);
  }
  return ids;
}

std::string markdown_contents(const Document& d) {
  std::ostringstream out;
  out << "Contents:\n\n";
  for (const auto& b : d.blocks) {
    if (b.kind != Block::Kind::heading || b.level > 3) continue;
    out << std::string(b.level == 3 ? 2 : 0, ' ') << "- " << md_cell(b.text) << '\n';
  }
  return out.str() + '\n';
}

std::string html_contents(const Document& d, const std::vector<std::string>& ids) {
  std::ostringstream out;
  out << "<nav id=\"contents\">\n<h2>Contents</h2>\n<ul>\n";
  std::size_t i = 0;
  bool nested = false;
  for (const auto& b : d.blocks) {
    if (b.kind != Block::Kind::heading) continue;
    const std::string& id = ids[i++];
    if (b.level > 3) continue;
    if (b.level == 3 && !nested) out << "<ul>\n";
    if (b.level == 2 && nested) out << "</ul>\n";
    nested = b.level == 3;
    out << "<li><a href=\"#" << id << "\">" << escape_xml(b.text) << "</a></li>\n";
  }
  if (nested) out << "</ul>\n";
  return out.str() + "</ul>\n</nav>\n";
}

const std::string& entry(const std::vector<std::string>& v, std::size_t i) {
  static const std::string none;
  return i < v.size() ? v[i] : none;
}

void html_table(std::ostream& out, const Table& t) {
  out << "<table>\n<tr>";
  for (const auto& h : t.header) out << "<th>" << escape_xml(h) << "</th>";
  out << "</tr>\n";
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const std::string& id = entry(t.row_ids, r);
    out << (id.empty() ? "<tr>" : "<tr id=\"" + escape_xml(id) + "\">");
    static const std::vector<std::string> no_links;
    const auto& links = r < t.links.size() ? t.links[r] : no_links;
    for (std::size_t c = 0; c < t.rows[r].size(); ++c) {
      const std::string& href = entry(links, c);
      const std::string text = escape_xml(t.rows[r][c]);
      out << "<td>"
          << (href.empty() ? text : "<a href=\"" + escape_xml(href) + "\">" + text + "</a>")
          << "</td>";
    }
    out << "</tr>\n";
  }
  out << "</table>\n";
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

std::string anchor_id(const std::string& prefix, const std::string& text) {
  std::string id = prefix;
  for (unsigned char ch : text) {
    const bool plain = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') ||
                       (ch >= '0' && ch <= '9') || ch == '_' || ch == '.';
    if (plain) {
      id += static_cast<char>(ch);
    } else if (ch == ' ') {
      id += '_';
    } else {
      id += fmt::format("-{:02x}", ch);
    }
  }
  return id;
}

std::string anchor_link(const std::string& prefix, const std::string& text) {
  std::string link = "#";
  link += anchor_id(prefix, text);
  return link;
}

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
  bool contents = false;
  for (const auto& b : d.blocks) {
    switch (b.kind) {
      case Block::Kind::heading:
        if (!std::exchange(contents, true)) out << markdown_contents(d);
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
  const std::vector<std::string> ids = heading_ids(d);
  bool first_paragraph = true;
  std::size_t heading = 0;
  for (const auto& b : d.blocks) {
    switch (b.kind) {
      case Block::Kind::heading:
        if (heading == 0) out << html_contents(d, ids);
        out << "<h" << b.level << " id=\"" << ids[heading++] << "\">" << escape_xml(b.text) << "</h"
            << b.level << ">\n";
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
        html_table(out, b.table);
        break;
    }
  }
  out << "</body>\n</html>\n";
  return out.str();
}

}  // namespace arcverify::reports
