#include "interp/ControlFlow.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <optional>

#include "interp/ProgramError.hpp"

namespace nurbsd::interp {

namespace {

using K = OwordKeyword;

std::string name_of(const std::string& label) { return "O" + label; }

// Where `what` is, seen from `here`: its line, and its file when that is another one.
std::string where_of(const SourceLocation& what, const SourceLocation& here) {
  if (what.file_name() == here.file_name()) return fmt::format("line {}", what.line);
  return fmt::format("{} line {}", what.file_name(), what.line);
}

bool ends_loop(K k) { return k == K::endwhile || k == K::while_loop || k == K::endrepeat; }

}  // namespace

void ControlFlow::require_seek(const SourceLocation& at, const char* what) const {
  if (!files_.can_seek())
    throw ProgramError(at, fmt::format("{} needs a program that can be read again: this one comes from a pipe", what));
}

bool ControlFlow::in_call() const { return innermost_call() != nullptr; }

const ControlFlow::Frame* ControlFlow::innermost_call() const {
  auto call = std::find_if(frames_.rbegin(), frames_.rend(), [](const Frame& f) {
    return f.kind == FrameKind::call || f.kind == FrameKind::fanuc_call;
  });
  return call == frames_.rend() ? nullptr : &*call;
}

std::string ControlFlow::no_file(const std::string& label) const {
  const std::string file = subroutine_file_name(label);
  if (file.empty())
    return fmt::format(", and {} is no file name (letters, digits, _ - and . only): a program cannot name a path",
                       name_of(label));
  if (path_.empty()) return fmt::format(", and there is no subroutine path to look for {} in", file);
  return fmt::format(", and no {} is in {}", file, path_.described());
}

bool ControlFlow::skip(const LexedLine& line, bool m99, const SourceLocation& at) {
  Skip& s = *skip_;
  if (s.kind == SkipKind::definition && s.fanuc) {
    if (m99) skip_.reset();
    return false;
  }
  if (!line.oword) return false;
  const OwordStatement& o = *line.oword;
  if (s.kind == SkipKind::search) {
    // Definitions met on the way are remembered; the one searched for is called. A subroutine
    // file gives its own subroutine only (LinuxCNC): another one in it is not taken.
    if (o.keyword != K::sub && o.keyword != K::program_number) return false;
    if (s.in_file && o.label != s.label) return false;
    if (!definitions_.count(o.label))
      definitions_.emplace(o.label, Definition{files_.mark(), at, o.keyword == K::program_number});
    if (o.label != s.label) return false;
    Skip done = std::move(s);
    skip_.reset();
    enter(definitions_.at(done.label), done.label, std::move(done.arguments), done.at, done.fanuc, done.repeats,
          done.resume);
    return false;
  }
  if (o.label != s.label) return false;
  switch (s.kind) {
    case SkipKind::definition:
      if (o.keyword != K::endsub) return false;
      skip_.reset();
      return false;
    case SkipKind::to_branch:
      if (o.keyword != K::elseif_branch && o.keyword != K::else_branch && o.keyword != K::endif) return false;
      skip_.reset();
      arrived_at_branch_ = o.label;
      return true;
    case SkipKind::past:
      if (o.keyword != s.until && !(s.until == K::endwhile && ends_loop(o.keyword))) return false;
      skip_.reset();
      return false;
    case SkipKind::to:
      if (o.keyword != s.until) return false;
      skip_.reset();
      return true;
    case SkipKind::search: break;
  }
  return false;
}

void ControlFlow::end_of_stream(const SourceLocation& at) const {
  if (skip_) {
    const Skip& s = *skip_;
    switch (s.kind) {
      case SkipKind::search:
        throw ProgramError(s.at, fmt::format("subroutine {} is not defined in this program{}", name_of(s.label),
                                             no_file(s.label)));
      case SkipKind::definition:
        throw ProgramError(s.at, s.fanuc ? fmt::format("subprogram {} has no M99 to end it", name_of(s.label))
                                         : fmt::format("{} sub has no {} endsub", name_of(s.label), name_of(s.label)));
      default:
        throw ProgramError(s.at, fmt::format("{} has no end: the program ends while looking for it", name_of(s.label)));
    }
  }
  if (!frames_.empty()) {
    const Frame& f = frames_.back();
    throw ProgramError(f.at, fmt::format("the program ends inside {} ({}): it is never closed", name_of(f.label),
                                         f.kind == FrameKind::branch ? "if" : f.kind == FrameKind::call ? "a call" : "a loop"));
  }
  (void)at;
}

void ControlFlow::end_of_file(const SourceLocation& at) const {
  if (skip_ && skip_->kind == SkipKind::search && skip_->in_file)
    throw ProgramError(skip_->at, fmt::format("{} has no {}: a subroutine file holds the subroutine it is named after",
                                              *files_.file_name(), skip_->fanuc ? name_of(skip_->label)
                                                                           : name_of(skip_->label) + " sub"));
  const Frame* call = innermost_call();
  const std::string label = call ? call->label : std::string("?");
  const bool fanuc = call && call->kind == FrameKind::fanuc_call;
  throw ProgramError(at, fmt::format("the subroutine file ends inside {} (called at {}): it has no {}", name_of(label),
                                     call ? where_of(call->at, at) : "?", fanuc ? "M99" : name_of(label) + " endsub"));
}

void ControlFlow::execute(const OwordStatement& s, const SourceLocation& at) {
  switch (s.keyword) {
    case K::sub:
    case K::program_number:
      define(s, at, s.keyword == K::program_number);
      return;
    case K::call:
      call(s.label, s.arguments, at, false, 1);
      return;
    case K::endsub:
    case K::return_from:
      leave_call(s, at);
      return;
    case K::if_branch:
    case K::elseif_branch:
    case K::else_branch:
    case K::endif:
      branch_statement(s, at);
      return;
    default:
      loop_statement(s, at);
      return;
  }
}

void ControlFlow::define(const OwordStatement& s, const SourceLocation& at, bool fanuc) {
  if (fanuc && s.label.front() == '<')
    throw ProgramError(at, fmt::format("{} alone names the main program: it may only stand before its first block",
                                       name_of(s.label)));
  if (in_call())
    throw ProgramError(at, fmt::format("{} is defined inside a subroutine: definitions cannot nest", name_of(s.label)));
  auto found = definitions_.find(s.label);
  // Met again at its own line: the main program run again by M99.
  if (found != definitions_.end() &&
      (found->second.at.line != at.line || found->second.at.file_name() != at.file_name()))
    throw ProgramError(at, fmt::format("{} is defined twice (first at {})", name_of(s.label),
                                       where_of(found->second.at, at)));
  if (found == definitions_.end()) definitions_.emplace(s.label, Definition{files_.mark(), at, fanuc});
  skip_ = Skip{SkipKind::definition, s.label, K::endsub, fanuc, at, {}, {}};
}

void ControlFlow::call(const std::string& label, std::vector<double> arguments, const SourceLocation& at, bool fanuc,
                       int repeats) {
  require_seek(at, fanuc ? "M98" : "a subroutine call");
  if (static_cast<std::size_t>(std::count_if(frames_.begin(), frames_.end(), [](const Frame& f) {
        return f.kind == FrameKind::call || f.kind == FrameKind::fanuc_call;
      })) >= limits_.max_call_depth)
    throw ProgramError(at, fmt::format("calls nest deeper than {} (the call depth limit): does {} call itself "
                                       "without end?",
                                       limits_.max_call_depth, name_of(label)));
  auto found = definitions_.find(label);
  if (found == definitions_.end()) {
    // Not defined yet: its own file first, as LinuxCNC looks, then read on for it and come back.
    const ProgramMark resume = files_.mark();
    if (const std::optional<std::filesystem::path> file = path_.find(label)) {
      if (!files_.open(*file))
        throw ProgramError(at, fmt::format("{} cannot be opened for {}", file->string(), name_of(label)));
      skip_ = Skip{SkipKind::search, label, K::sub, fanuc, at, std::move(arguments), resume, repeats, true};
      return;
    }
    // A later definition in a subroutine file is not looked for (LinuxCNC, issue #3880): it would
    // stand beside the file's own subroutine.
    if (!files_.in_program())
      throw ProgramError(at, fmt::format("subroutine {} is not defined before this call{}: a subroutine file can call "
                                         "the program's subroutines and subroutine files only",
                                         name_of(label), no_file(label)));
    skip_ = Skip{SkipKind::search, label, K::sub, fanuc, at, std::move(arguments), resume, repeats};
    return;
  }
  enter(found->second, label, std::move(arguments), at, fanuc, repeats, files_.mark());
}

void ControlFlow::enter(const Definition& d, const std::string& label, std::vector<double> arguments,
                        const SourceLocation& at, bool fanuc, int repeats, const ProgramMark& resume) {
  if (d.fanuc != fanuc)
    throw ProgramError(at, fanuc ? fmt::format("M98 calls {}, an O-word sub (at {}): call it with {} call",
                                               name_of(label), where_of(d.at, at), name_of(label))
                                 : fmt::format("{} call names a Fanuc subprogram (at {}): call it with M98 P{}",
                                               name_of(label), where_of(d.at, at), label));
  frames_.push_back(Frame{fanuc ? FrameKind::fanuc_call : FrameKind::call, label, resume, at, std::max(repeats, 1)});
  if (!fanuc) parameters_.push_call(arguments);
  files_.seek(d.body);
}

void ControlFlow::leave_call(const OwordStatement& s, const SourceLocation& at) {
  // `return` may stand inside a loop or an if of the sub, under their label (LinuxCNC);
  // `endsub` closes the sub it names.
  auto call = std::find_if(frames_.rbegin(), frames_.rend(), [](const Frame& f) {
    return f.kind == FrameKind::call || f.kind == FrameKind::fanuc_call;
  });
  if (call == frames_.rend() || call->kind != FrameKind::call ||
      (s.keyword == K::endsub && call->label != s.label))
    throw ProgramError(at, fmt::format("{} {} outside a call of {}", name_of(s.label), to_string(s.keyword),
                                       name_of(s.label)));
  ProgramMark resume = call->mark;
  frames_.erase(std::next(call).base(), frames_.end());
  parameters_.pop_call();
  parameters_.set_named("_VALUE_RETURNED", s.arguments.empty() ? 0.0 : 1.0);
  parameters_.set_named("_VALUE", s.arguments.empty() ? 0.0 : s.arguments.front());
  files_.seek(resume);
}

void ControlFlow::call_fanuc(const std::string& label, int repeats, const SourceLocation& at) {
  call(label, {}, at, true, repeats);
}

void ControlFlow::fanuc_return(const SourceLocation& at) {
  if (frames_.empty() || frames_.back().kind != FrameKind::fanuc_call) {
    if (std::any_of(frames_.begin(), frames_.end(), [](const Frame& f) { return f.kind == FrameKind::fanuc_call; }))
      throw ProgramError(at, "M99 inside an O-word construct that is still open");
    // M99 in the main program: start it again (Fanuc), within the iteration limit.
    require_seek(at, "M99 in the main program");
    if (!frames_.empty())
      throw ProgramError(at, "M99 ends the main program inside an O-word construct that is still open");
    jump_back(ProgramMark{}, at);
    return;
  }
  Frame& f = frames_.back();
  if (--f.remaining > 0) {
    jump_back(definitions_.at(f.label).body, at);
    return;
  }
  ProgramMark resume = f.mark;
  frames_.pop_back();
  files_.seek(resume);
}

void ControlFlow::jump_back(const ProgramMark& mark, const SourceLocation& at) {
  if (++iterations_ > limits_.max_iterations)
    throw ProgramError(at, fmt::format("more than {} loop iterations (the iteration limit): this program would "
                                       "not end",
                                       limits_.max_iterations));
  files_.seek(mark);
}

double ControlFlow::condition(const OwordStatement& s, const SourceLocation& at) const {
  if (s.arguments.size() != 1)
    throw ProgramError(at, fmt::format("{} {} needs one [condition]", name_of(s.label), to_string(s.keyword)));
  return s.arguments.front();
}

ControlFlow::Frame* ControlFlow::innermost_loop(const std::string& label) {
  for (auto f = frames_.rbegin(); f != frames_.rend(); ++f) {
    if (f->kind == FrameKind::call || f->kind == FrameKind::fanuc_call) return nullptr;
    if (f->label == label && f->kind != FrameKind::branch) return &*f;
  }
  return nullptr;
}

void ControlFlow::loop_statement(const OwordStatement& s, const SourceLocation& at) {
  Frame* top = frames_.empty() ? nullptr : &frames_.back();
  bool top_is = top && top->label == s.label;
  switch (s.keyword) {
    case K::do_loop:
      require_seek(at, "a do loop");
      frames_.push_back(Frame{FrameKind::do_loop, s.label, files_.mark(), at, 0});
      return;
    case K::while_loop:
      if (top_is && top->kind == FrameKind::do_loop) {
        if (condition(s, at) != 0.0)
          jump_back(top->mark, at);
        else
          frames_.pop_back();
        return;
      }
      require_seek(at, "a while loop");
      if (condition(s, at) != 0.0) {
        frames_.push_back(Frame{FrameKind::while_loop, s.label, files_.line_start(), at, 0});
      } else {
        skip_ = Skip{SkipKind::past, s.label, K::endwhile, false, at, {}, {}};
      }
      return;
    case K::endwhile:
      if (!top_is || top->kind != FrameKind::while_loop)
        throw ProgramError(at, fmt::format("{} endwhile without its {} while", name_of(s.label), name_of(s.label)));
      {
        ProgramMark back = top->mark;
        frames_.pop_back();
        jump_back(back, at);
      }
      return;
    case K::repeat: {
      double n = condition(s, at);
      if (n >= 1.0) {
        require_seek(at, "repeat");
        frames_.push_back(Frame{FrameKind::repeat, s.label, files_.mark(), at, static_cast<int>(n)});
      } else {
        skip_ = Skip{SkipKind::past, s.label, K::endrepeat, false, at, {}, {}};
      }
      return;
    }
    case K::endrepeat:
      if (!top_is || top->kind != FrameKind::repeat)
        throw ProgramError(at, fmt::format("{} endrepeat without its {} repeat", name_of(s.label), name_of(s.label)));
      if (--top->remaining > 0)
        jump_back(top->mark, at);
      else
        frames_.pop_back();
      return;
    case K::break_loop:
    case K::continue_loop: {
      Frame* loop = innermost_loop(s.label);
      if (!loop)
        throw ProgramError(at, fmt::format("{} {} outside its loop", name_of(s.label), to_string(s.keyword)));
      FrameKind kind = loop->kind;
      ProgramMark mark = loop->mark;
      while (&frames_.back() != loop) frames_.pop_back();
      K end = kind == FrameKind::while_loop ? K::endwhile : kind == FrameKind::do_loop ? K::while_loop : K::endrepeat;
      if (s.keyword == K::break_loop) {
        frames_.pop_back();
        skip_ = Skip{SkipKind::past, s.label, end, false, at, {}, {}};
      } else if (kind == FrameKind::while_loop) {
        frames_.pop_back();
        jump_back(mark, at);
      } else {
        skip_ = Skip{SkipKind::to, s.label, end, false, at, {}, {}};
      }
      return;
    }
    default:
      throw ProgramError(at, fmt::format("{} {} is not a loop statement", name_of(s.label), to_string(s.keyword)));
  }
}

void ControlFlow::branch_statement(const OwordStatement& s, const SourceLocation& at) {
  bool arrived = arrived_at_branch_ && *arrived_at_branch_ == s.label;
  arrived_at_branch_.reset();
  bool in_taken = !frames_.empty() && frames_.back().kind == FrameKind::branch && frames_.back().label == s.label;
  switch (s.keyword) {
    case K::if_branch:
      if (condition(s, at) != 0.0)
        frames_.push_back(Frame{FrameKind::branch, s.label, {}, at, 0});
      else
        skip_ = Skip{SkipKind::to_branch, s.label, K::endif, false, at, {}, {}};
      return;
    case K::elseif_branch:
    case K::else_branch:
      if (in_taken) {
        frames_.pop_back();
        skip_ = Skip{SkipKind::past, s.label, K::endif, false, at, {}, {}};
        return;
      }
      if (!arrived)
        throw ProgramError(at, fmt::format("{} {} without its {} if", name_of(s.label), to_string(s.keyword),
                                           name_of(s.label)));
      if (s.keyword == K::else_branch || condition(s, at) != 0.0)
        frames_.push_back(Frame{FrameKind::branch, s.label, {}, at, 0});
      else
        skip_ = Skip{SkipKind::to_branch, s.label, K::endif, false, at, {}, {}};
      return;
    case K::endif:
      if (in_taken) {
        frames_.pop_back();
        return;
      }
      if (!arrived)
        throw ProgramError(at, fmt::format("{} endif without its {} if", name_of(s.label), name_of(s.label)));
      return;
    default: return;
  }
}

}  // namespace nurbsd::interp
