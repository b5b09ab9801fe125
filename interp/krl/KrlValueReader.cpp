#include "interp/krl/KrlValueReader.hpp"

#include <fmt/format.h>

#include <cmath>

namespace nurbsd::interp::krl {

namespace {

using Type = KrlValue::Type;
using Kind = KrlToken::Kind;

constexpr const char* pose_keys[] = {"X", "Y", "Z", "A", "B", "C"};
constexpr const char* axis_keys[] = {"A1", "A2", "A3", "A4", "A5", "A6"};
constexpr const char* external_keys[] = {"E1", "E2", "E3", "E4", "E5", "E6"};

}  // namespace

KrlValue KrlValueReader::aggregate(KrlTokenCursor& c, const KrlToken& open, std::optional<Type> expected) const {
  // Optional KUKA type prefix: {E6POS: X 1, ...}
  const KrlToken* prefix = c.peek();
  if (const KrlToken* colon = c.peek(1);
      colon && prefix->kind == Kind::name && colon->kind == Kind::punct && colon->text == ":") {
    const auto named = type_of(prefix->text);
    if (!named)
      c.fail(*prefix, fmt::format("{} is not a supported structure type (POS, E6POS, FRAME, AXIS, E6AXIS)", prefix->text));
    if (expected && !compatible(*expected, *named))
      c.fail(*prefix, fmt::format("a {} value cannot be given to a {}", prefix->text, type_name(*expected)));
    if (!expected) expected = named;
    c.skip();
    c.skip();
  }
  KrlValue v;
  int axis_family = expected ? int(is_axis(*expected)) : -1;  // -1: not known yet
  bool any = false;
  while (!c.take_punct('}')) {
    if (any) c.expect_punct(',', "',' or '}'");
    const KrlToken& key = c.take("a component name");
    if (key.kind != Kind::name) c.fail(key, fmt::format("expected a component name, found '{}'", key.text));
    int index = -1;
    bool axis_key = false, external = false;
    for (int i = 0; i < 6; ++i) {
      if (key.text == pose_keys[i]) index = i;
      if (key.text == axis_keys[i]) index = i, axis_key = true;
      if (key.text == external_keys[i]) index = i, external = true;
    }
    const bool is_st = key.text == "S" || key.text == "T";
    if (index < 0 && !is_st) c.fail(key, fmt::format("unknown component '{}'", key.text));
    if (!external) {
      const bool key_axis = axis_key;
      if (axis_family >= 0 && axis_family != int(key_axis))
        c.fail(key, fmt::format("component {} does not belong to {}", key.text,
                                expected ? type_name(*expected) : (axis_family ? "AXIS" : "POS")));
      axis_family = int(key_axis);
    }
    const double x = c.number(key.text.c_str());
    if (!std::isfinite(x)) c.fail(key, fmt::format("{} is not finite", key.text));
    if (external) {
      if (x != 0.0) c.fail(key, fmt::format("external axis {} is not supported: this machine has none", key.text));
    } else if (is_st) {
      if (expected == Type::frame) c.fail(key, "a FRAME has no S and T");
      if (x != std::floor(x) || x < 0 || x > 255) c.fail(key, fmt::format("{} must be an integer 0..255", key.text));
      (key.text == "S" ? v.status : v.turn) = static_cast<int>(x);
    } else {
      v.values[index] = x;
    }
    any = true;
  }
  if (!any) c.fail(open, "empty aggregate");
  v.type = expected ? *expected : (axis_family == 1 ? Type::axis : Type::pos);
  return v;
}

KrlValue KrlValueReader::read(KrlTokenCursor& c, std::optional<Type> expected, const char* what) const {
  const KrlToken& t = c.take(what);
  if (t.kind == Kind::punct && t.text == "{") return aggregate(c, t, expected);
  if (t.kind == Kind::name) {
    if (t.text == "$NULLFRAME") {
      KrlValue v;
      v.type = Type::frame;
      v.values.fill(0.0);
      return v;
    }
    if (t.text.front() == '$') c.fail(t, fmt::format("system variable {} is not supported here", t.text));
    const auto found = variables_.find(t.text);
    if (found == variables_.end()) c.fail(t, fmt::format("unknown variable '{}'", t.text));
    if (expected && !compatible(*expected, found->second.type))
      c.fail(t, fmt::format("{} is of type {}, expected {}", t.text, type_name(found->second.type), type_name(*expected)));
    return found->second;
  }
  c.fail(t, fmt::format("expected {}, found '{}'", what, t.text));
}

void KrlValueReader::declare(KrlTokenCursor& c) {
  c.take("DECL");
  const KrlToken& type_token = c.take("a type");
  const auto type = type_of(type_token.text);
  if (type_token.kind != Kind::name || !type)
    c.fail(type_token, fmt::format("DECL of {} is not supported: POS, E6POS, FRAME, AXIS or E6AXIS", type_token.text));
  const KrlToken& name = c.take("a variable name");
  if (name.kind != Kind::name || name.text.front() == '$' || name.text.find('.') != std::string::npos)
    c.fail(name, fmt::format("'{}' is not a variable name", name.text));
  if (variables_.count(name.text)) c.fail(name, fmt::format("{} is declared twice", name.text));
  if (const KrlToken* t = c.peek(); t && t->kind == Kind::punct && t->text == "[")
    c.fail(*t, "arrays are not supported");
  KrlValue v;
  v.type = *type;
  if (c.take_punct('=')) {
    v = read(c, type, "a value");
    v.type = *type;
  }
  c.expect_end("the declaration");
  variables_[name.text] = v;
}

void KrlValueReader::assign(KrlTokenCursor& c) {
  const KrlToken& target = c.take("a variable");
  const std::string base = target.text.substr(0, target.text.find('.'));
  const auto found = variables_.find(base);
  if (found == variables_.end()) c.fail(target, fmt::format("unknown variable '{}'", base));
  KrlValue& var = found->second;
  c.expect_punct('=', "'='");
  if (base.size() == target.text.size()) {
    KrlValue v = read(c, var.type, "a value");
    v.type = var.type;
    if (var.type == Type::frame && (v.status || v.turn)) v.status.reset(), v.turn.reset();
    var = v;
  } else {
    const std::string part = target.text.substr(base.size() + 1);
    const double x = c.number(part.c_str());
    bool done = false;
    for (int i = 0; i < 6; ++i) {
      if ((is_axis(var.type) ? axis_keys[i] : pose_keys[i]) == part) var.values[i] = x, done = true;
    }
    if (!is_axis(var.type) && var.type != Type::frame && (part == "S" || part == "T")) {
      (part == "S" ? var.status : var.turn) = static_cast<int>(x);
      done = true;
    }
    if (!done) c.fail(target, fmt::format("{} has no component {}", type_name(var.type), part));
  }
  c.expect_end("the assignment");
}

}  // namespace nurbsd::interp::krl
