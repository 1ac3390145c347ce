#pragma once
// Tables indexed by dense ids. Ids are signed (-1 means "none": a control node's leaf, a literal
// without a complement), tables are contiguous, so every read used to cast
// the id to std::size_t at the subscript: noise that hid which kind of id indexed which table, and a
// negative id turned into a huge index without a word. IdVector and IdSpan take the id itself,
// name the id kind in their type, and check that it is not negative and in range when
// BTFORGE_CHECKED_IDS is defined: the Debug configuration defines it (the sanitizer build of
// `make test` is Debug, so the whole suite runs checked), the -O2 Release build does not, so the
// planner's inner loops pay nothing (our Release keeps assert() live, CMakeLists.txt says why).
// The Id parameter is a plain alias today (LiteralId == ActionId == LeafId == std::int32_t, see
// btforge/model/grounding.hpp); should the ids become distinct types, only to_index below needs
// to learn them.
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <type_traits>
#include <utility>
#include <vector>

#if defined(BTFORGE_CHECKED_IDS)
#define BTFORGE_ID_CHECK(condition, what) assert((condition) && what)
#else
#define BTFORGE_ID_CHECK(condition, what) static_cast<void>(0)
#endif

namespace btforge::bt {

// The table index of a dense id, checked for the -1 of "none" (and any other negative id).
template <class Id>
constexpr std::size_t to_index(Id id) noexcept {
  static_assert(std::is_integral_v<Id> && std::is_signed_v<Id>, "ids are signed integers");
  BTFORGE_ID_CHECK(id >= 0, "a negative id (\"none\") used as a table index");
  return static_cast<std::size_t>(id);
}

// A read-only view of a table owned elsewhere (a std::vector field another struct keeps as a
// vector), indexed by Id. It does not own: it must not outlive the table, so it cannot be made
// from a temporary.
template <class T, class Id = std::int32_t>
class IdSpan {
 public:
  IdSpan() = default;
  IdSpan(const std::vector<T>& table) : data_(table.data()), size_(table.size()) {}  // NOLINT: a view
  IdSpan(const std::vector<T>&&) = delete;

  const T& operator[](Id id) const {
    BTFORGE_ID_CHECK(to_index(id) < size_, "id past the end of its table");
    return data_[to_index(id)];
  }
  // True when `id` names an entry (not negative, not past the end): for ids read from a file.
  bool contains(Id id) const { return id >= 0 && static_cast<std::size_t>(id) < size_; }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  const T* begin() const { return data_; }
  const T* end() const { return data_ + size_; }

 private:
  const T* data_ = nullptr;
  std::size_t size_ = 0;
};

// A table that owns its entries, indexed by Id: a std::vector whose operator[] takes the id.
// Everything but indexing is the vector's own (sizes stay std::size_t); vector() hands the
// vector to an interface that wants one.
template <class T, class Id = std::int32_t>
class IdVector {
 public:
  using value_type = T;
  using iterator = typename std::vector<T>::iterator;
  using const_iterator = typename std::vector<T>::const_iterator;

  IdVector() = default;
  explicit IdVector(std::size_t n, const T& value = T()) : v_(n, value) {}
  explicit IdVector(std::vector<T> v) : v_(std::move(v)) {}
  IdVector(std::initializer_list<T> init) : v_(init) {}

  decltype(auto) operator[](Id id) {
    BTFORGE_ID_CHECK(to_index(id) < v_.size(), "id past the end of its table");
    return v_[to_index(id)];
  }
  decltype(auto) operator[](Id id) const {
    BTFORGE_ID_CHECK(to_index(id) < v_.size(), "id past the end of its table");
    return v_[to_index(id)];
  }
  bool contains(Id id) const { return id >= 0 && static_cast<std::size_t>(id) < v_.size(); }

  std::size_t size() const { return v_.size(); }
  bool empty() const { return v_.empty(); }
  void assign(std::size_t n, const T& value) { v_.assign(n, value); }
  void resize(std::size_t n, const T& value = T()) { v_.resize(n, value); }
  void reserve(std::size_t n) { v_.reserve(n); }
  void clear() { v_.clear(); }
  void push_back(const T& value) { v_.push_back(value); }
  void push_back(T&& value) { v_.push_back(std::move(value)); }
  template <class... Args>
  decltype(auto) emplace_back(Args&&... args) {
    return v_.emplace_back(std::forward<Args>(args)...);
  }
  iterator begin() { return v_.begin(); }
  iterator end() { return v_.end(); }
  const_iterator begin() const { return v_.begin(); }
  const_iterator end() const { return v_.end(); }

  const std::vector<T>& vector() const { return v_; }
  std::vector<T>& vector() { return v_; }
  operator IdSpan<T, Id>() const { return IdSpan<T, Id>(v_); }  // NOLINT: a view of it

  bool operator==(const IdVector& o) const { return v_ == o.v_; }
  bool operator!=(const IdVector& o) const { return v_ != o.v_; }

 private:
  std::vector<T> v_;
};

}  // namespace btforge::bt
