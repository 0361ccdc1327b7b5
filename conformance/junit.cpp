#include "conformance/junit.h"

#include <sstream>

namespace fragcheck::conformance {

namespace {

std::string xml_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '&': o += "&amp;"; break;
      case '"': o += "&quot;"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 && c != '\n' && c != '\t') o += ' ';
        else o += c;
    }
  }
  return o;
}

std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }

}  // namespace

std::string junit_xml(const std::vector<CaseResult>& results) {
  std::ostringstream out;
  int failures = 0, skipped = 0;
  for (const auto& r : results) {
    failures += r.outcome == Outcome::kFail;
    skipped += r.outcome == Outcome::kSkip;
  }
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out << "<testsuite name=\"fragcheck\" tests=\"" << results.size() << "\" failures=\"" << failures
      << "\" skipped=\"" << skipped << "\">\n";
  for (const auto& r : results) {
    out << "  <testcase classname=\"" << xml_escape(r.suite) << "\" name=\"" << xml_escape(r.name)
        << "\" time=\"" << r.ms / 1000.0 << "\"";
    if (r.outcome == Outcome::kPass) {
      out << "/>\n";
      continue;
    }
    out << ">\n";
    if (r.outcome == Outcome::kFail)
      out << "    <failure message=\"" << xml_escape(first_line(r.reason)) << "\">" << xml_escape(r.reason) << "</failure>\n";
    else
      out << "    <skipped message=\"" << xml_escape(first_line(r.reason)) << "\"/>\n";
    out << "  </testcase>\n";
  }
  out << "</testsuite>\n";
  return out.str();
}

}  // namespace fragcheck::conformance
