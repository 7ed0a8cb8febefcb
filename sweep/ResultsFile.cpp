#include "sweep/ResultsFile.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "core/Error.h"

namespace legsim {
namespace {

[[noreturn]] void systemError(const std::string& what, const std::string& path) {
  throw std::runtime_error(what + " " + path + ": " + std::strerror(errno));
}

int caseId(const std::string& field) {
  size_t used = 0;
  int id = std::stoi(field, &used);
  if (used != field.size() || id < 0) throw std::invalid_argument(field);
  return id;
}

void writeAll(int fd, const std::string& text, const std::string& path) {
  // One write(2) per row: on a regular file a process kill cannot split it; a short write (disk
  // full) is finished, and a torn row after a crash is cut off on resume.
  size_t done = 0;
  while (done < text.size()) {
    ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) systemError("cannot write", path);
    done += static_cast<size_t>(n);
  }
}

}  // namespace

std::string csvLine(const std::vector<std::string>& fields) {
  std::string line;
  for (size_t i = 0; i < fields.size(); ++i) {
    const std::string& f = fields[i];
    if (i) line += ',';
    if (f.find_first_of(",\"\n\r") == std::string::npos) {
      line += f;
      continue;
    }
    line += '"';
    for (char c : f) line += c == '"' ? std::string("\"\"") : std::string(1, c);
    line += '"';
  }
  return line;
}

bool parseCsvLine(const std::string& line, std::vector<std::string>& fields) {
  fields.assign(1, "");
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    char c = line[i];
    if (quoted) {
      if (c != '"')
        fields.back() += c;
      else if (i + 1 < line.size() && line[i + 1] == '"')
        fields.back() += '"', ++i;
      else
        quoted = false;
    } else if (c == '"' && fields.back().empty()) {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return !quoted;
}

ResultsTable readResults(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot read the results file");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  ResultsTable t;
  size_t pos = 0;
  int line = 0;
  std::vector<std::string> fields;
  std::map<int, int> lineOfCase;  // a case has one row: a second one is an edited file
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    bool last = end == std::string::npos || end + 1 == text.size();
    std::string row = text.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
    ++line;
    bool whole = end != std::string::npos && parseCsvLine(row, fields);
    if (whole && line == 1) {
      t.header = fields;
    } else if (whole && fields.size() == t.header.size()) {
      int id = -1;
      try {
        id = caseId(fields[0]);
      } catch (const std::exception&) {
        throw InputError(path + ":" + std::to_string(line) +
                         ": case: expected a case id (an "
                         "integer from 0), got \"" +
                         fields[0] + "\"");
      }
      if (auto [at, fresh] = lineOfCase.emplace(id, line); !fresh)
        throw InputError(path + ":" + std::to_string(line) + ": case " + fields[0] +
                         ": a second row for this case (the first is on line " +
                         std::to_string(at->second) + "); expected one row per case");
      t.rows.push_back(fields);
    } else if (last) {
      t.tornTail = true;  // killed while writing it
      break;
    } else {
      throw InputError(path + ":" + std::to_string(line) + ": expected a row of " +
                       std::to_string(t.header.size()) + " fields, got a broken line");
    }
    pos = end + 1;
    t.completeBytes = pos;
  }
  return t;
}

std::set<int> caseIds(const ResultsTable& t) {
  std::set<int> ids;
  for (const auto& r : t.rows) ids.insert(caseId(r[0]));
  return ids;
}

void writeSortedResults(ResultsTable t, const std::string& path) {
  std::stable_sort(t.rows.begin(), t.rows.end(),
                   [](const auto& a, const auto& b) { return caseId(a[0]) < caseId(b[0]); });
  std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) systemError("cannot write", tmp);
    out << csvLine(t.header) << "\n";
    for (const auto& r : t.rows) out << csvLine(r) << "\n";
    out.flush();
    if (!out) systemError("cannot write", tmp);
  }
  std::filesystem::rename(tmp, path);
}

ResultsFile::ResultsFile(const std::string& path, const std::vector<std::string>& header)
    : path_(path) {
  if (std::filesystem::exists(path)) {
    ResultsTable t = readResults(path);
    if (t.header.empty()) {  // killed before the header was written: start afresh
      t.tornTail = true, t.completeBytes = 0;
    } else if (t.header != header)
      throw InputError(path + ": its columns (" + csvLine(t.header).substr(0, 200) +
                       "...) are not those of this sweep: resume it with the sweep file that "
                       "started it, or give another --out");
    if (t.tornTail && ::truncate(path.c_str(), static_cast<off_t>(t.completeBytes)) != 0)
      systemError("cannot cut the torn last line of", path);
    done_ = caseIds(t);
    fd_ = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
    if (fd_ >= 0 && t.header.empty()) writeAll(fd_, csvLine(header) + "\n", path_);
  } else {
    fd_ = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd_ >= 0) writeAll(fd_, csvLine(header) + "\n", path_);
  }
  if (fd_ < 0) systemError("cannot open", path);
}

ResultsFile::~ResultsFile() {
  if (fd_ >= 0) ::close(fd_);
}

void ResultsFile::append(const std::vector<std::string>& row) {
  writeAll(fd_, csvLine(row) + "\n", path_);
  if (::fdatasync(fd_) != 0) systemError("cannot flush", path_);
}

}  // namespace legsim
