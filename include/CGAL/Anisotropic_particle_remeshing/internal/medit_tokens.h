// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_MEDIT_TOKENS_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_MEDIT_TOKENS_H

#include <CGAL/Anisotropic_particle_remeshing/IO/read_metric_file.h>
#include <CGAL/Anisotropic_particle_remeshing/errors.h>

#include <cctype>
#include <charconv>
#include <cstddef>
#include <fstream>
#include <iterator>
#include <string>

namespace CGAL {
namespace Anisotropic_particle_remeshing {
namespace internal {

// The tokens of a Medit ASCII file (.mesh, .sol: libMeshb's text format), with the line
// of each.  Tokens are separated by blanks and line ends; '#' starts a comment that runs
// to the end of the line.  The whole file is read at once: Medit files are read in full
// by every tool that uses them, and the tokens are views into that buffer.
class Medit_tokens
{
public:
  Medit_tokens(const std::string& path, const std::string& kind)
    : m_path(path)
  {
    std::ifstream in;
    open_input_file(path, kind, in);
    m_text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    if(in.bad())
      throw Bad_input_error(path + ": read error in the " + kind);
    if(m_text.compare(0, 3, "\xEF\xBB\xBF") == 0) // UTF-8 byte order mark
      m_pos = 3;
  }

  const std::string& path() const { return m_path; }

  // Moves to the next token; false at the end of the file (the line stays the last one).
  bool next()
  {
    const std::size_t n = m_text.size();
    for(;;)
    {
      while(m_pos < n && is_blank(m_text[m_pos]))
      {
        if(m_text[m_pos] == '\n')
          ++m_line;
        ++m_pos;
      }
      if(m_pos < n && m_text[m_pos] == '#')
      {
        while(m_pos < n && m_text[m_pos] != '\n')
          ++m_pos;
        continue;
      }
      break;
    }
    if(m_pos == n)
    {
      m_token.clear();
      m_at_end = true;
      return false;
    }
    const std::size_t begin = m_pos;
    while(m_pos < n && !is_blank(m_text[m_pos]) && m_text[m_pos] != '#')
      ++m_pos;
    m_token.assign(m_text, begin, m_pos - begin);
    m_token_line = m_line;
    ++m_count;
    return true;
  }

  // Moves to the next token if the current one is consumed; see consume().
  bool peek()
  {
    if(m_pending)
      return !m_at_end;
    m_pending = true;
    return next();
  }

  // Marks the token found by peek() as used.
  void consume() { m_pending = false; }

  // Reads one token (peek() and consume()); false at the end of the file.
  bool read()
  {
    const bool ok = peek();
    consume();
    return ok;
  }

  const std::string& token() const { return m_token; }
  // the line of the current token (at the end of the file: of the last one)
  std::size_t line() const { return m_token_line; }
  // the size of the file in bytes: an upper bound for the memory to reserve
  std::size_t file_size() const { return m_text.size(); }

  // A section keyword starts with a letter; "nan" and "inf" are bad numbers instead.
  static bool is_keyword(const std::string& t)
  {
    if(t.empty() || !std::isalpha(static_cast<unsigned char>(t[0])))
      return false;
    std::string lower;
    for(char c : t)
      lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return lower != "nan" && lower != "inf" && lower != "infinity";
  }

  // Throws naming the file and the line of the current token.
  [[noreturn]] void fail(const std::string& what) const
  {
    throw Bad_input_error(m_path, line(), what);
  }

  // Reads a count (a non-negative integer): `what` it is, found `after` what.
  std::size_t read_count(const std::string& after, const std::string& what)
  {
    if(!read())
      fail("the file ends after '" + after + "', where " + what + " is expected");
    unsigned long long n = 0;
    const char* first = m_token.data();
    const char* last = first + m_token.size();
    const std::from_chars_result r = std::from_chars(first, last, n);
    if(r.ec != std::errc() || r.ptr != last)
      fail("expected " + what + " (a non-negative integer) after '" + after + "', got '" + m_token + "'");
    return static_cast<std::size_t>(n);
  }

  // Skips the data of a section that is not read: the tokens up to the next keyword.
  void skip_section()
  {
    while(peek() && !is_keyword(m_token))
      consume();
  }

private:
  static bool is_blank(char c)
  {
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
  }

  std::string m_path, m_text, m_token;
  std::size_t m_pos = 0, m_line = 1, m_token_line = 1, m_count = 0;
  bool m_at_end = false, m_pending = false;
};

// "1 vertex", "2 vertices"
inline std::string medit_count(std::size_t n, const std::string& one, const std::string& many)
{
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

// Reads the entity data of a section: `n` entities of `width` tokens each, called `one`
// and `many` ("vertex", "vertices"); `section` is the keyword.  `value(k, j)` gets the
// j-th token of entity k (0-based) as the current token of `in`.  A keyword or the end
// of the file within the data, or a number after it, is a count error, with its line.
template <typename Value>
void read_medit_entities(Medit_tokens& in, const std::string& section, std::size_t n,
                         std::size_t width, const std::string& one, const std::string& many,
                         const Value& value)
{
  const std::string announced = "the " + section + " section announces " + medit_count(n, one, many);
  for(std::size_t k = 0; k < n; ++k)
    for(std::size_t j = 0; j < width; ++j)
    {
      const bool end = !in.peek();
      if(end || Medit_tokens::is_keyword(in.token()))
      {
        const std::string next = end ? "the file ends" : "'" + in.token() + "' follows";
        if(j == 0)
          in.fail(announced + " but has " + (k == 0 ? "none" : "only " + std::to_string(k)) + " (" + next + ")");
        in.fail(announced + ", and " + one + " " + std::to_string(k + 1) + " has " + std::to_string(j)
                + " of its " + std::to_string(width) + " values (" + next + ")");
      }
      in.consume();
      value(k, j);
    }
  if(in.peek() && !Medit_tokens::is_keyword(in.token()))
    in.fail(announced + " but has more values: '" + in.token() + "'");
}

// The header of a Medit file: "MeshVersionFormatted V" with V in 1..4 (the text form of
// all four versions is the same; they differ in binary files only).
inline void read_medit_version(Medit_tokens& in, const std::string& kind)
{
  if(!in.peek())
    throw Bad_input_error(in.path() + ": the file is empty");
  if(!in.read() || in.token() != "MeshVersionFormatted")
    in.fail("the file does not start with 'MeshVersionFormatted' (a Medit " + kind + " file), but '"
            + in.token() + "'");
  const std::size_t version = in.read_count("MeshVersionFormatted", "the version");
  if(version < 1 || version > 4)
    in.fail("unsupported MeshVersionFormatted " + std::to_string(version) + " (1 to 4 are read)");
}

// "Dimension D" with D = 2 or 3.
inline int read_medit_dimension(Medit_tokens& in)
{
  const std::size_t d = in.read_count("Dimension", "the dimension");
  if(d != 2 && d != 3)
    in.fail("unsupported Dimension " + std::to_string(d) + " (2 or 3 are read)");
  return static_cast<int>(d);
}

// The current token as a finite number, else a failure naming `what`.
inline double medit_number(const Medit_tokens& in, const std::string& what)
{
  double x = 0.0;
  if(!parse_finite_number(in.token(), x))
    in.fail(what + "value is not a finite number: '" + in.token() + "'");
  return x;
}

} // namespace internal
} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_INTERNAL_MEDIT_TOKENS_H
