#pragma once
// What a stage computed, kept with the key it was computed from: the stage says what its
// result depends on by the key struct it passes (a mesh id, an array and its revision, a
// transfer function, a view, ...), and the value is recomputed exactly when the key
// differs from the stored one. This replaces hand-kept validity flags, which every new
// input had to remember to clear. GL-free.
//   StageCache<RangesKey, std::vector<ScalarRange>> ranges;
//   const auto& r = ranges.get(key, [&] { return cellScalarRanges(mesh, values); });
// A key is any struct with operator== (usually `= default`). A value may be move-only
// (GL handles); a value of std::monostate marks work whose result lives elsewhere (a
// sorter's preparation, an order in a GPU buffer). If the computation throws, the cache
// keeps what it had, so the next call tries again.
#include <optional>
#include <type_traits>
#include <utility>
#include <variant>

namespace ptvr {

template <class Key, class Value = std::monostate>
class StageCache {
public:
  // True when nothing is stored or the stored value was computed from another key.
  bool stale(const Key& key) const { return !key_ || !(*key_ == key); }

  // Recomputes the value with make() when stale(key); true when it did. make() returns
  // the new Value (or nothing, for std::monostate).
  template <class Make>
  bool refresh(const Key& key, Make&& make) {
    if (!stale(key)) return false;
    if constexpr (std::is_void_v<std::invoke_result_t<Make>>) {
      make();
      value_.emplace();
    } else {
      value_.emplace(make());
    }
    key_ = key;
    return true;
  }

  // The value for `key`, computed by make() when stale(key).
  template <class Make>
  Value& get(const Key& key, Make&& make) {
    refresh(key, std::forward<Make>(make));
    return *value_;
  }

  // Stores a value computed elsewhere (a stage that builds in place) under `key`.
  Value& store(const Key& key, Value value) {
    value_.emplace(std::move(value));
    key_ = key;
    return *value_;
  }

  bool has() const { return value_.has_value(); }
  // The stored value and its key; only when has().
  Value& value() { return *value_; }
  const Value& value() const { return *value_; }
  const Key& key() const { return *key_; }

  // Forgets the value: the next refresh() recomputes whatever the key.
  void reset() {
    value_.reset();
    key_.reset();
  }

private:
  std::optional<Key> key_;
  std::optional<Value> value_;
};

}  // namespace ptvr
