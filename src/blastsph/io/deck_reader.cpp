/// \file deck_reader.cpp
/// Implementation of the strict TOML deck reader (see deck_reader.hpp).
#include "blastsph/io/deck_reader.hpp"
#include "blastsph/io/json.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>
#include <unordered_map>

namespace blastsph::io {

namespace detail {

/// Read record of one table.
struct TableState {
  DeckState* deck = nullptr;
  const toml::table* src = nullptr;  ///< source table (an empty one if synthesized)
  toml::table* out = nullptr;        ///< its mirror in DeckState::resolved
  std::string path;
  toml::source_position where{};     ///< position for "missing key" errors
  std::set<std::string, std::less<>> used;  ///< keys read
  std::vector<std::string> known;    ///< keys asked about (did-you-mean candidates)
  std::vector<std::string> order;    ///< resolved keys, in order of first record
  std::map<std::string, TableState*, std::less<>> children;
  std::map<std::string, std::vector<TableState*>, std::less<>> arrays;
};

/// Everything a Deck owns; addresses of TableStates and tables are stable.
struct DeckState {
  std::string file;
  toml::table doc;
  toml::table resolved;
  std::deque<TableState> tables;  ///< tables.front() is the root
  std::deque<toml::table> empties;

  TableState& make(const toml::table* src, toml::table* out, std::string path, toml::source_position where) {
    TableState& t = tables.emplace_back();
    t.deck = this, t.src = src, t.out = out, t.path = std::move(path), t.where = where;
    return t;
  }
};

}  // namespace detail

using detail::DeckState;
using detail::TableState;

namespace {

std::string format_what(const std::string& file, std::uint32_t line, std::uint32_t col,
                        const std::string& key_path, const std::string& msg) {
  std::string s = file + ":" + std::to_string(line) + ":" + std::to_string(col) + ": ";
  if (!key_path.empty()) s += "key '" + key_path + "': ";
  return s + msg;
}

/// Shortest round-trip form; fixed notation for moderate magnitudes, otherwise
/// scientific with a bare exponent ("1e-7", "6.02e23").
std::string fmt_double(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  const double a = std::fabs(v);
  const bool fixed = a == 0.0 || (a >= 1e-5 && a < 1e16);
  char buf[400];
  auto res = std::to_chars(buf, buf + sizeof(buf), v,
                           fixed ? std::chars_format::fixed : std::chars_format::scientific);
  std::string s(buf, res.ptr);
  if (const auto e = s.find('e'); e != std::string::npos) {
    std::size_t d = e + 1;
    if (s[d] == '+') s.erase(d, 1);
    if (s[d] == '-') ++d;
    while (d + 1 < s.size() && s[d] == '0') s.erase(d, 1);
  }
  return s;
}

bool is_bare_key(std::string_view k) {
  return !k.empty() && std::all_of(k.begin(), k.end(), [](unsigned char c) {
    return std::isalnum(c) || c == '_' || c == '-';
  });
}

std::string quote_string(std::string_view s) {
  std::string q = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') {
      q += '\\';
      q += static_cast<char>(c);
    } else if (c < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof(buf), "\\u%04X", static_cast<unsigned>(c));
      q += buf;
    } else {
      q += static_cast<char>(c);
    }
  }
  return q + "\"";
}

std::string key_str(std::string_view k) { return is_bare_key(k) ? std::string(k) : quote_string(k); }

std::string join(const std::string& parent, std::string_view key) {
  return parent.empty() ? key_str(key) : parent + "." + key_str(key);
}

std::string indexed(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

std::string type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a floating-point number";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::date: return "a date";
    case toml::node_type::time: return "a time";
    case toml::node_type::date_time: return "a date-time";
    default: return "nothing";
  }
}

/// Optimal-string-alignment (restricted Damerau-Levenshtein) distance,
/// case-insensitive.
std::size_t osa_distance(std::string_view a, std::string_view b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
  auto lc = [](char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); };
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = lc(a[i - 1]) == lc(b[j - 1]) ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && lc(a[i - 1]) == lc(b[j - 2]) && lc(a[i - 2]) == lc(b[j - 1])) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[n][m];
}

/// The candidate nearest to `word`, if near enough to be a plausible typo.
std::optional<std::string> closest(std::string_view word, const std::vector<std::string>& candidates) {
  const std::size_t n = word.size();
  const std::size_t limit = n <= 2 ? 0 : n <= 4 ? 1 : n <= 8 ? 2 : 3;
  std::optional<std::string> best;
  std::size_t best_d = limit + 1;
  for (const auto& c : candidates) {
    if (const std::size_t d = c == word ? limit + 1 : osa_distance(word, c); d < best_d) best_d = d, best = c;
  }
  return best;
}

std::string quoted_list(std::vector<std::string> items) {
  std::string s;
  for (std::size_t i = 0; i < items.size(); ++i) s += (i ? ", '" : "'") + items[i] + "'";
  return s;
}

DeckError error_at(const TableState& t, const toml::node& n, const std::string& path, std::string msg) {
  const auto p = n.source().begin;
  return DeckError(t.deck->file, p.line, p.column, path, std::move(msg));
}

DeckError missing(const TableState& t, std::string_view key) {
  return DeckError(t.deck->file, t.where.line, t.where.column, join(t.path, key),
                   "required key is missing");
}

void note_known(TableState& t, std::string_view key) {
  if (std::find(t.known.begin(), t.known.end(), key) == t.known.end()) t.known.emplace_back(key);
}

/// Looks a key up and marks it read.
const toml::node* take(TableState& t, std::string_view key) {
  note_known(t, key);
  const toml::node* n = t.src->get(key);
  if (n) t.used.emplace(key);
  return n;
}

template <class V>
void record(TableState& t, std::string_view key, V&& v) {
  if (!t.out->contains(key)) t.order.emplace_back(key);
  t.out->insert_or_assign(key, std::forward<V>(v));
}

template <class T>
decltype(auto) to_resolved(const T& v) {
  if constexpr (std::is_same_v<T, std::vector<double>> || std::is_same_v<T, std::vector<std::string>>) {
    toml::array a;
    for (const auto& x : v) a.push_back(x);
    return a;
  } else {
    return v;
  }
}

void check_range(const TableState& t, const toml::node& n, const std::string& path, double v,
                 const std::string& shown, const Range& r) {
  if (!r.contains(v)) throw error_at(t, n, path, "must be " + r.describe() + ", got " + shown);
}

double as_double(const TableState& t, const toml::node& n, const std::string& path, const Range& r) {
  if (!n.is_number()) throw error_at(t, n, path, "expected a number, got " + type_name(n));
  const double v = n.is_integer() ? static_cast<double>(n.as_integer()->get()) : n.as_floating_point()->get();
  if (!std::isfinite(v)) throw error_at(t, n, path, "expected a finite number, got " + fmt_double(v));
  check_range(t, n, path, v, fmt_double(v), r);
  return v;
}

std::int64_t as_int(const TableState& t, const toml::node& n, const std::string& path, const Range& r) {
  std::int64_t v = 0;
  if (const auto* i = n.as_integer()) {
    v = i->get();
  } else if (const auto* f = n.as_floating_point()) {
    const double x = f->get();
    if (!std::isfinite(x) || x != std::trunc(x) || std::fabs(x) > 9.0e18) {
      throw error_at(t, n, path, "expected an integer, got " + fmt_double(x));
    }
    v = static_cast<std::int64_t>(x);
  } else {
    throw error_at(t, n, path, "expected an integer, got " + type_name(n));
  }
  check_range(t, n, path, static_cast<double>(v), std::to_string(v), r);
  return v;
}

bool as_bool(const TableState& t, const toml::node& n, const std::string& path) {
  if (const auto* b = n.as_boolean()) return b->get();
  throw error_at(t, n, path, "expected a boolean, got " + type_name(n));
}

std::string as_string(const TableState& t, const toml::node& n, const std::string& path) {
  if (const auto* s = n.as_string()) return s->get();
  throw error_at(t, n, path, "expected a string, got " + type_name(n));
}

std::string as_choice(const TableState& t, const toml::node& n, const std::string& path,
                      const std::vector<std::string>& choices) {
  std::string s = as_string(t, n, path);
  if (std::find(choices.begin(), choices.end(), s) != choices.end()) return s;
  std::string msg = "must be one of " + quoted_list(choices) + ", got '" + s + "'";
  if (auto near = closest(s, choices)) msg += "; did you mean '" + *near + "'?";
  throw error_at(t, n, path, msg);
}

const toml::array& as_array(const TableState& t, const toml::node& n, const std::string& path,
                            int expected_size, const char* what) {
  const std::string want = "an array of " +
                           (expected_size >= 0 ? std::to_string(expected_size) + " " : std::string()) + what;
  const auto* a = n.as_array();
  if (!a) throw error_at(t, n, path, "expected " + want + ", got " + type_name(n));
  if (expected_size >= 0 && a->size() != static_cast<std::size_t>(expected_size)) {
    throw error_at(t, n, path, "expected " + want + ", got " + std::to_string(a->size()) +
                                   (a->size() == 1 ? " element" : " elements"));
  }
  return *a;
}

std::vector<double> as_vec(const TableState& t, const toml::node& n, const std::string& path,
                           int expected_size, const Range& r) {
  const toml::array& a = as_array(t, n, path, expected_size, "numbers");
  std::vector<double> v;
  for (std::size_t i = 0; i < a.size(); ++i) v.push_back(as_double(t, a[i], indexed(path, i), r));
  return v;
}

std::vector<std::string> as_string_vec(const TableState& t, const toml::node& n, const std::string& path) {
  const toml::array& a = as_array(t, n, path, -1, "strings");
  std::vector<std::string> v;
  for (std::size_t i = 0; i < a.size(); ++i) v.push_back(as_string(t, a[i], indexed(path, i)));
  return v;
}

/// Reads and records a present key through `conv`; nullopt if absent.
template <class T, class Conv>
std::optional<T> read(TableState& t, std::string_view key, Conv conv) {
  const toml::node* n = take(t, key);
  if (!n) return std::nullopt;
  T v = conv(*n, join(t.path, key));
  record(t, key, to_resolved(v));
  return v;
}

template <class T, class Conv>
T read_required(TableState& t, std::string_view key, Conv conv) {
  if (auto v = read<T>(t, key, conv)) return *std::move(v);
  throw missing(t, key);
}

template <class T, class Conv>
T read_or(TableState& t, std::string_view key, T fallback, Conv conv) {
  if (auto v = read<T>(t, key, conv)) return *std::move(v);
  // an unbounded default (h_max, dt_max, p_min = +-inf) cannot be written in
  // TOML that the reader accepts back: leave it out of the resolved deck, so
  // that reading the resolved deck gives the same default again
  if constexpr (std::is_same_v<T, double>) {
    if (!std::isfinite(fallback)) return fallback;
  }
  record(t, key, to_resolved(fallback));
  return fallback;
}

/// Unknown keys of one table, in source order.
void collect_unknown(const TableState& t, std::vector<DeckError>& out) {
  for (auto&& [k, v] : *t.src) {
    const std::string_view key = k.str();
    if (t.used.count(key)) continue;
    auto p = k.source().begin;
    if (p.line == 0) p = v.source().begin;
    std::string msg = "unknown key";
    if (auto near = closest(key, t.known)) {
      msg += "; did you mean '" + *near + "'?";
    } else if (!t.known.empty() && !(t.known.size() == 1 && t.known[0] == key)) {
      std::vector<std::string> valid;
      std::copy_if(t.known.begin(), t.known.end(), std::back_inserter(valid),
                   [&](const std::string& c) { return c != key; });
      std::sort(valid.begin(), valid.end());
      msg += "; valid keys here: " + quoted_list(valid);
    }
    out.emplace_back(t.deck->file, p.line, p.column, join(t.path, key), msg);
  }
}

void sort_errors(std::vector<DeckError>& e) {
  std::stable_sort(e.begin(), e.end(), [](const DeckError& a, const DeckError& b) {
    return a.line() != b.line() ? a.line() < b.line() : a.column() < b.column();
  });
}

// ---- resolved-deck writer ---------------------------------------------------

using Orders = std::unordered_map<const toml::table*, const std::vector<std::string>*>;

std::vector<std::string> ordered_keys(const toml::table& t, const Orders& orders) {
  std::vector<std::string> keys;
  if (auto it = orders.find(&t); it != orders.end()) {
    std::copy_if(it->second->begin(), it->second->end(), std::back_inserter(keys),
                 [&](const std::string& k) { return t.contains(k); });
  }
  for (auto&& [k, v] : t) {
    if (std::find(keys.begin(), keys.end(), k.str()) == keys.end()) keys.emplace_back(k.str());
  }
  return keys;
}

bool is_table_array(const toml::node& n) {
  const auto* a = n.as_array();
  return a && !a->empty() && a->is_array_of_tables();
}

void emit_inline(std::ostream& os, const toml::node& n, const Orders& orders) {
  if (const auto* s = n.as_string()) {
    os << quote_string(s->get());
  } else if (const auto* f = n.as_floating_point()) {
    std::string x = fmt_double(f->get());
    if (x.find_first_of(".eninf") == std::string::npos) x += ".0";
    os << x;
  } else if (const auto* in = n.as_integer()) {
    os << in->get();
  } else if (const auto* b = n.as_boolean()) {
    os << (b->get() ? "true" : "false");
  } else if (const auto* a = n.as_array()) {
    os << "[";
    for (std::size_t i = 0; i < a->size(); ++i) emit_inline(os << (i ? ", " : ""), (*a)[i], orders);
    os << "]";
  } else if (const auto* t = n.as_table()) {
    os << "{";
    bool first = true;
    for (const auto& k : ordered_keys(*t, orders)) {
      emit_inline(os << (first ? " " : ", ") << key_str(k) << " = ", *t->get(k), orders);
      first = false;
    }
    os << (first ? "}" : " }");
  } else {
    os << toml::toml_formatter(n);  // dates and times
  }
}

void emit_section(std::ostream& os, const toml::table& t, const std::string& prefix, const Orders& orders) {
  const auto keys = ordered_keys(t, orders);
  for (const auto& k : keys) {
    const toml::node& n = *t.get(k);
    if (n.is_table() || is_table_array(n)) continue;
    emit_inline(os << key_str(k) << " = ", n, orders);
    os << "\n";
  }
  for (const auto& k : keys) {
    const toml::node& n = *t.get(k);
    const std::string name = prefix + key_str(k);
    if (const auto* sub = n.as_table()) {
      const bool bare = std::any_of(sub->begin(), sub->end(), [](const auto& kv) {
        return !kv.second.is_table() && !is_table_array(kv.second);
      });
      if (bare || sub->empty()) os << "\n[" << name << "]\n";  // else its sub-tables define it
      emit_section(os, *sub, name + ".", orders);
    } else if (is_table_array(n)) {
      for (const auto& e : *n.as_array()) {
        os << "\n[[" << name << "]]\n";
        emit_section(os, *e.as_table(), name + ".", orders);
      }
    }
  }
}

}  // namespace

// ---- DeckError, Range --------------------------------------------------------

DeckError::DeckError(std::string file, std::uint32_t line, std::uint32_t column, std::string key_path,
                     std::string message)
    : std::runtime_error(format_what(file, line, column, key_path, message)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      key_path_(std::move(key_path)),
      message_(std::move(message)) {}

bool Range::contains(double v) const noexcept {
  const bool lo = min_inclusive ? v >= min : v > min;
  const bool hi = max_inclusive ? v <= max : v < max;
  return lo && hi;
}

std::string Range::describe() const {
  const bool has_lo = std::isfinite(min), has_hi = std::isfinite(max);
  if (has_lo && has_hi) {
    return std::string("in ") + (min_inclusive ? "[" : "(") + fmt_double(min) + ", " + fmt_double(max) +
           (max_inclusive ? "]" : ")");
  }
  if (has_lo) return (min_inclusive ? ">= " : "> ") + fmt_double(min);
  if (has_hi) return (max_inclusive ? "<= " : "< ") + fmt_double(max);
  return "finite";
}

// ---- DeckTable ----------------------------------------------------------------

const std::string& DeckTable::path() const { return t_->path; }
const std::string& DeckTable::file() const { return deck_->file; }

bool DeckTable::has(std::string_view key) const {
  note_known(*t_, key);
  return t_->src->contains(key);
}

std::vector<std::string> DeckTable::keys() const {
  std::vector<std::pair<toml::source_position, std::string>> k;
  for (auto&& [key, v] : *t_->src) k.emplace_back(key.source().begin, std::string(key.str()));
  std::stable_sort(k.begin(), k.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::string> out;
  for (auto& e : k) out.push_back(std::move(e.second));
  return out;
}

// Each accessor pairs a read mode (required, fallback, optional) with a converter.
#define BLASTSPH_CONV(expr) [&](const toml::node& n, const std::string& p) { return expr; }
using Str = std::string;
using Strs = std::vector<std::string>;
using Vec = std::vector<double>;

double DeckTable::get_double(std::string_view k, const Range& r) const {
  return read_required<double>(*t_, k, BLASTSPH_CONV(as_double(*t_, n, p, r)));
}
double DeckTable::get_double_or(std::string_view k, double fallback, const Range& r) const {
  return read_or<double>(*t_, k, fallback, BLASTSPH_CONV(as_double(*t_, n, p, r)));
}
std::optional<double> DeckTable::find_double(std::string_view k, const Range& r) const {
  return read<double>(*t_, k, BLASTSPH_CONV(as_double(*t_, n, p, r)));
}
std::int64_t DeckTable::get_int(std::string_view k, const Range& r) const {
  return read_required<std::int64_t>(*t_, k, BLASTSPH_CONV(as_int(*t_, n, p, r)));
}
std::int64_t DeckTable::get_int_or(std::string_view k, std::int64_t fallback, const Range& r) const {
  return read_or<std::int64_t>(*t_, k, fallback, BLASTSPH_CONV(as_int(*t_, n, p, r)));
}
std::optional<std::int64_t> DeckTable::find_int(std::string_view k, const Range& r) const {
  return read<std::int64_t>(*t_, k, BLASTSPH_CONV(as_int(*t_, n, p, r)));
}
bool DeckTable::get_bool(std::string_view k) const {
  return read_required<bool>(*t_, k, BLASTSPH_CONV(as_bool(*t_, n, p)));
}
bool DeckTable::get_bool_or(std::string_view k, bool fallback) const {
  return read_or<bool>(*t_, k, fallback, BLASTSPH_CONV(as_bool(*t_, n, p)));
}
std::optional<bool> DeckTable::find_bool(std::string_view k) const {
  return read<bool>(*t_, k, BLASTSPH_CONV(as_bool(*t_, n, p)));
}
Str DeckTable::get_string(std::string_view k) const {
  return read_required<Str>(*t_, k, BLASTSPH_CONV(as_string(*t_, n, p)));
}
Str DeckTable::get_string_or(std::string_view k, std::string_view fallback) const {
  return read_or<Str>(*t_, k, Str(fallback), BLASTSPH_CONV(as_string(*t_, n, p)));
}
std::optional<Str> DeckTable::find_string(std::string_view k) const {
  return read<Str>(*t_, k, BLASTSPH_CONV(as_string(*t_, n, p)));
}
Str DeckTable::get_choice(std::string_view k, const Strs& choices) const {
  return read_required<Str>(*t_, k, BLASTSPH_CONV(as_choice(*t_, n, p, choices)));
}
Str DeckTable::get_choice(std::string_view k, const Strs& choices, std::string_view fallback) const {
  return read_or<Str>(*t_, k, Str(fallback), BLASTSPH_CONV(as_choice(*t_, n, p, choices)));
}
std::optional<Str> DeckTable::find_choice(std::string_view k, const Strs& choices) const {
  return read<Str>(*t_, k, BLASTSPH_CONV(as_choice(*t_, n, p, choices)));
}
Vec DeckTable::get_vec(std::string_view k, int size, const Range& r) const {
  return read_required<Vec>(*t_, k, BLASTSPH_CONV(as_vec(*t_, n, p, size, r)));
}
Vec DeckTable::get_vec_or(std::string_view k, const Vec& fallback, int size, const Range& r) const {
  return read_or<Vec>(*t_, k, fallback, BLASTSPH_CONV(as_vec(*t_, n, p, size, r)));
}
std::optional<Vec> DeckTable::find_vec(std::string_view k, int size, const Range& r) const {
  return read<Vec>(*t_, k, BLASTSPH_CONV(as_vec(*t_, n, p, size, r)));
}
Strs DeckTable::get_string_vec(std::string_view k) const {
  return read_required<Strs>(*t_, k, BLASTSPH_CONV(as_string_vec(*t_, n, p)));
}
Strs DeckTable::get_string_vec_or(std::string_view k, const Strs& fallback) const {
  return read_or<Strs>(*t_, k, fallback, BLASTSPH_CONV(as_string_vec(*t_, n, p)));
}
#undef BLASTSPH_CONV

std::optional<DeckTable> DeckTable::find_table(std::string_view key) const {
  if (auto it = t_->children.find(key); it != t_->children.end()) return DeckTable(deck_, it->second);
  const toml::node* n = take(*t_, key);
  if (!n) return std::nullopt;
  const std::string p = join(t_->path, key);
  const toml::table* src = n->as_table();
  if (!src) throw error_at(*t_, *n, p, "expected a table, got " + type_name(*n));
  record(*t_, key, toml::table{});
  TableState& c = deck_->make(src, t_->out->get(key)->as_table(), p, src->source().begin);
  t_->children.emplace(std::string(key), &c);
  return DeckTable(deck_, &c);
}

DeckTable DeckTable::table(std::string_view key) const {
  if (auto t = find_table(key)) return *t;
  throw missing(*t_, key);
}

DeckTable DeckTable::optional_table(std::string_view key) const {
  if (auto t = find_table(key)) return *t;
  record(*t_, key, toml::table{});
  TableState& c = deck_->make(&deck_->empties.emplace_back(), t_->out->get(key)->as_table(),
                              join(t_->path, key), t_->where);
  t_->children.emplace(std::string(key), &c);
  return DeckTable(deck_, &c);
}

std::vector<DeckTable> DeckTable::array_of_tables(std::string_view key) const {
  std::vector<DeckTable> result;
  auto it = t_->arrays.find(key);
  if (it == t_->arrays.end()) {
    const toml::node* n = take(*t_, key);
    if (!n) return result;
    const std::string p = join(t_->path, key);
    const auto* a = n->as_array();
    if (!a) throw error_at(*t_, *n, p, "expected an array of tables ([[" + p + "]]), got " + type_name(*n));
    for (std::size_t i = 0; i < a->size(); ++i) {
      if (!(*a)[i].is_table()) {
        throw error_at(*t_, (*a)[i], indexed(p, i), "expected a table, got " + type_name((*a)[i]));
      }
    }
    record(*t_, key, toml::array{});
    toml::array* out = t_->out->get(key)->as_array();
    std::vector<TableState*> states;
    for (std::size_t i = 0; i < a->size(); ++i) {
      out->push_back(toml::table{});
      const toml::table* src = (*a)[i].as_table();
      states.push_back(&deck_->make(src, out->back().as_table(), indexed(p, i), src->source().begin));
    }
    it = t_->arrays.emplace(std::string(key), std::move(states)).first;
  }
  for (TableState* s : it->second) result.push_back(DeckTable(deck_, s));
  return result;
}

const toml::node* DeckTable::raw(std::string_view key) const { return take(*t_, key); }

void DeckTable::consume(std::string_view key) const { take(*t_, key); }

DeckError DeckTable::error(std::string_view key, std::string message) const {
  if (const toml::node* n = t_->src->get(key)) return error_at(*t_, *n, join(t_->path, key), std::move(message));
  return DeckError(deck_->file, t_->where.line, t_->where.column, join(t_->path, key), std::move(message));
}

void DeckTable::finish() const {
  std::vector<DeckError> errors;
  collect_unknown(*t_, errors);
  sort_errors(errors);
  if (!errors.empty()) throw errors.front();
}

void DeckTable::put_resolved(std::string_view key, const toml::node& value) const {
  if (t_->children.count(key) || t_->arrays.count(key)) {
    throw std::logic_error("DeckTable::set_resolved: '" + join(t_->path, key) +
                           "' is an opened sub-table; override its keys through its own DeckTable");
  }
  record(*t_, key, value);
}

// ---- Deck ---------------------------------------------------------------------

Deck Deck::parse(std::string text, std::string file_name) {
  auto state = std::make_shared<DeckState>();
  state->file = std::move(file_name);
  try {
    state->doc = toml::parse(std::string_view(text), std::string_view(state->file));
  } catch (const toml::parse_error& e) {
    const auto p = e.source().begin;
    throw DeckError(state->file, p.line, p.column, "", std::string(e.description()));
  }
  state->make(&state->doc, &state->resolved, "", state->doc.source().begin);
  if (state->tables.front().where.line == 0) state->tables.front().where = {1, 1};
  return Deck(std::move(state));
}

Deck Deck::load(const std::string& path) {
  if (std::filesystem::is_directory(path)) {
    throw DeckError(path, 0, 0, "", "cannot open deck file: is a directory");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DeckError(path, 0, 0, "", std::string("cannot open deck file: ") + std::strerror(errno));
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw DeckError(path, 0, 0, "", "cannot read deck file");
  return parse(std::move(ss).str(), path);
}

DeckTable Deck::root() { return DeckTable(state_, &state_->tables.front()); }

std::vector<DeckError> Deck::unknown_keys() const {
  std::vector<DeckError> errors;
  for (const TableState& t : state_->tables) collect_unknown(t, errors);
  sort_errors(errors);
  return errors;
}

void Deck::check_all() const {
  auto errors = unknown_keys();
  if (!errors.empty()) throw errors.front();
}

toml::table Deck::resolved() const { return state_->resolved; }

std::string Deck::resolved_text() const {
  Orders orders;
  for (const TableState& t : state_->tables) orders.emplace(t.out, &t.order);
  std::ostringstream os;
  emit_section(os, state_->resolved, "", orders);
  std::string s = std::move(os).str();
  s.erase(0, s.find_first_not_of('\n'));
  return s;
}

void Deck::write_resolved(const std::string& path, std::string_view header) const {
  write_text_atomic(path, std::string(header) + resolved_text());  // temporary name, then renamed
}

const std::string& Deck::file() const { return state_->file; }

}  // namespace blastsph::io
