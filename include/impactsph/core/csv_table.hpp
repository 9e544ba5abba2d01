// SPDX-License-Identifier: BSD-2-Clause
// CSV tables with a header row of plain names (identifiers, unique in the table: numpy's
// genfromtxt(names=True) and pandas take them as they are) and their units in a sidecar beside
// the table, FILE-metadata.json, in the form of the W3C "CSV on the Web" metadata
// (https://www.w3.org/TR/tabular-metadata/):
//
//   {"@context": "http://www.w3.org/ns/csvw", "url": "impact.csv",
//    "tableSchema": {"null": ["", "nan", "-"], "columns": [
//      {"name": "t", "titles": ["t[s]", "t"], "datatype": "double", "schema:unitText": "s",
//       "dc:description": "simulated time from the start"}, ...]}}
//
// "titles" holds the header cell of the earlier form name[unit] first, then the name (the cell
// as written, which CSVW processors match against the header); "-" is the unit of a
// dimensionless column; the cells "nan" (a value that does not exist) and "-" (not defined, in
// the fits' tables) read as null. python/impactsph/csvw.py writes the same form; the Python
// reader takes the units from the sidecar and still reads the earlier name[unit] headers.
//
// The standard library only (no PETSc, no MPI): the study fits (fit/) write their tables with it.
#pragma once
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

namespace impactsph {

struct CsvColumn {
  std::string name;         // the header cell: [A-Za-z_][A-Za-z0-9_]*, unique in the table
  std::string unit;         // "-": dimensionless
  std::string datatype;     // "double", "integer" or "string"
  std::string description;  // optional ("": none)
};

inline std::string CsvMetadataPath(const std::string &csv_path) {
  return csv_path + "-metadata.json";
}

// "" when every name is an identifier, unique in the table, and every datatype one of the three;
// else what is wrong.
inline std::string CsvColumnsProblem(const std::vector<CsvColumn> &columns) {
  if (columns.empty()) return "no columns";
  for (size_t j = 0; j < columns.size(); ++j) {
    const std::string &n = columns[j].name;
    bool ok = !n.empty() && !(n[0] >= '0' && n[0] <= '9');
    for (char c : n)
      ok = ok &&
           ((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_');
    if (!ok) return "column name '" + n + "' is not an identifier [A-Za-z_][A-Za-z0-9_]*";
    for (size_t i = 0; i < j; ++i)
      if (columns[i].name == n) return "column name '" + n + "' is repeated";
    const std::string &d = columns[j].datatype;
    if (d != "double" && d != "integer" && d != "string")
      return "column '" + n + "' has the datatype '" + d + "'";
    if (columns[j].unit.empty()) return "column '" + n + "' has no unit ('-' if dimensionless)";
  }
  return "";
}

// The header row: the names, comma-separated, with the newline.
inline std::string CsvHeader(const std::vector<CsvColumn> &columns) {
  std::string h;
  for (size_t j = 0; j < columns.size(); ++j) h += (j ? "," : "") + columns[j].name;
  return h + "\n";
}

// A JSON string.
inline std::string CsvJsonString(const std::string &s) {
  std::string o = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') {
      o += '\\';
      o += ch;
    } else if ((unsigned char)ch < 0x20) {
      char b[8];
      std::snprintf(b, sizeof b, "\\u%04x", (unsigned)ch);
      o += b;
    } else {
      o += ch;
    }
  }
  return o + "\"";
}

// The sidecar's text for the table named csv_file_name (its "url", relative to the sidecar), one
// column per line; description, when not empty, is the table's "dc:description".
inline std::string CsvMetadataText(const std::string &csv_file_name,
                                   const std::vector<CsvColumn> &columns,
                                   const std::string &description = "") {
  std::string t = "{\n  \"@context\": \"http://www.w3.org/ns/csvw\",\n  \"url\": " +
                  CsvJsonString(csv_file_name) + ",\n";
  if (!description.empty()) t += "  \"dc:description\": " + CsvJsonString(description) + ",\n";
  t += "  \"tableSchema\": {\n    \"null\": [\"\", \"nan\", \"-\"],\n    \"columns\": [\n";
  for (size_t j = 0; j < columns.size(); ++j) {
    const CsvColumn &c = columns[j];
    t += "      {\"name\": " + CsvJsonString(c.name) + ", \"titles\": [" +
         CsvJsonString(c.name + "[" + c.unit + "]") + ", " + CsvJsonString(c.name) +
         "], \"datatype\": " + CsvJsonString(c.datatype) +
         ", \"schema:unitText\": " + CsvJsonString(c.unit);
    if (!c.description.empty()) t += ", \"dc:description\": " + CsvJsonString(c.description);
    t += j + 1 < columns.size() ? "},\n" : "}\n";
  }
  return t + "    ]\n  }\n}\n";
}

// Closes a file written as tmp, flushed to disk, and renames it to path; on failure removes tmp
// (the previous path stays as it was) and *error names the file, the option that named it when
// given (" (-diag_csv)"), and the system's reason (e.g. No space left on device).
inline bool CloseAndRenameFile(FILE *fp, const std::string &tmp, const std::string &path,
                               const std::string &named_by, std::string *error) {
  int err = std::ferror(fp) ? (errno ? errno : EIO) : 0;
  if (std::fflush(fp) != 0 && !err) err = errno;
  if (!err && fsync(fileno(fp)) != 0 && errno != EINVAL) err = errno;
  if (std::fclose(fp) != 0 && !err) err = errno;
  if (!err && std::rename(tmp.c_str(), path.c_str()) != 0) err = errno;
  if (!err) return true;
  std::remove(tmp.c_str());
  *error = "cannot write " + path + named_by + ": " + std::strerror(err) + "; the previous " +
           path + ", if any, is unchanged";
  return false;
}

// Writes the sidecar of the table at csv_path (CsvMetadataPath) whole to a temporary file, flushed
// to disk, and renames it over its name, as the tables themselves are written. On failure the
// temporary file is removed, a previous sidecar stays as it was, and *error names the file and the
// system's reason (or what is wrong with the columns); returns false.
inline bool WriteCsvMetadata(const std::string &csv_path, const std::vector<CsvColumn> &columns,
                             const std::string &description, std::string *error) {
  const std::string path = CsvMetadataPath(csv_path), tmp = path + ".tmp";
  const std::string problem = CsvColumnsProblem(columns);
  if (!problem.empty()) {
    *error = "the columns of " + csv_path + ": " + problem;
    return false;
  }
  const std::string text =
      CsvMetadataText(std::filesystem::path(csv_path).filename().string(), columns, description);
  FILE *fp = std::fopen(tmp.c_str(), "w");
  if (!fp) {
    *error = "cannot write " + tmp + ": " + std::strerror(errno);
    return false;
  }
  std::fwrite(text.data(), 1, text.size(), fp);  // a short write sets the error flag
  return CloseAndRenameFile(fp, tmp, path, "", error);
}

}  // namespace impactsph
