#include "server/api/json_stream.h"

#include <algorithm>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_replace.h"
#include "google/protobuf/descriptor.h"
#include "google/protobuf/descriptor.pb.h"
#include "google/protobuf/util/json_util.h"

namespace luxbound::api {
namespace {

namespace pb = google::protobuf;
using pb::FieldDescriptor;

// Copies element i of the repeated field `f` of `from` to the end of the same field of `to`,
// or (i < 0) the singular field `f`.
void copy_value(const pb::Message& from, const FieldDescriptor& f, int i, pb::Message& to) {
  const pb::Reflection& r = *from.GetReflection();
  switch (f.cpp_type()) {
#define LUXBOUND_COPY(TYPE, Name)                             \
  case FieldDescriptor::CPPTYPE_##TYPE:                       \
    if (i < 0) {                                              \
      r.Set##Name(&to, &f, r.Get##Name(from, &f));            \
    } else {                                                  \
      r.Add##Name(&to, &f, r.GetRepeated##Name(from, &f, i)); \
    }                                                         \
    break;
    LUXBOUND_COPY(INT32, Int32)
    LUXBOUND_COPY(INT64, Int64)
    LUXBOUND_COPY(UINT32, UInt32)
    LUXBOUND_COPY(UINT64, UInt64)
    LUXBOUND_COPY(DOUBLE, Double)
    LUXBOUND_COPY(FLOAT, Float)
    LUXBOUND_COPY(BOOL, Bool)
    LUXBOUND_COPY(ENUM, EnumValue)
    LUXBOUND_COPY(STRING, String)
#undef LUXBOUND_COPY
    case FieldDescriptor::CPPTYPE_MESSAGE:
      if (i < 0) {
        r.MutableMessage(&to, &f)->CopyFrom(r.GetMessage(from, &f));
      } else {
        r.AddMessage(&to, &f)->CopyFrom(r.GetRepeatedMessage(from, &f, i));
      }
      break;
  }
}

class JsonStreamer {
 public:
  JsonStreamer(std::ostream& out, int chunk) : out_(out), chunk_(std::max(chunk, 1)) {}

  // Writes `m`, its opening brace where the stream is and its other lines `indent` spaces
  // further in than protobuf prints them on their own.
  absl::Status write(const pb::Message& m, int indent) {
    if (!in_pieces(m)) {
      std::string json;
      if (absl::Status s = print(m, &json); !s.ok()) return s;
      put(json, indent);
      return absl::OkStatus();
    }
    // The message without its long fields, then each of those in its place.
    const std::unique_ptr<pb::Message> skeleton(m.New());
    std::vector<const FieldDescriptor*> long_fields;
    const pb::Descriptor& type = *m.GetDescriptor();
    for (int k = 0; k < type.field_count(); ++k) {
      const FieldDescriptor& f = *type.field(k);
      if (is_long(m, f)) {
        long_fields.push_back(&f);
        if (!f.is_repeated()) skeleton->GetReflection()->MutableMessage(skeleton.get(), &f);
      } else if (!f.is_repeated()) {
        if (m.GetReflection()->HasField(m, &f)) copy_value(m, f, -1, *skeleton);
      } else {
        const int n = m.GetReflection()->FieldSize(m, &f);
        for (int i = 0; i < n; ++i) copy_value(m, f, i, *skeleton);
      }
    }
    std::string json;
    if (absl::Status s = print(*skeleton, &json); !s.ok()) return s;
    // Where each long field's placeholder ([] or the empty message) is in the skeleton.
    struct Place {
      size_t value_begin, value_end;
      const FieldDescriptor* field;
    };
    std::vector<Place> places;
    for (const FieldDescriptor* f : long_fields) {
      const std::string key = absl::StrCat("\n \"", f->name(), "\": ");
      const size_t at = json.find(key);
      if (at == std::string::npos) return not_found(*f);
      const size_t begin = at + key.size();
      // An empty message still prints its primitive fields; its own lines are indented
      // further, so its closing brace is the first one at this depth.
      size_t end = std::string::npos;
      if (json.compare(begin, 2, f->is_repeated() ? "[]" : "{}") == 0) {
        end = begin + 2;
      } else if (!f->is_repeated()) {
        end = json.find("\n }", begin);
        if (end != std::string::npos) end += 3;
      }
      if (end == std::string::npos) return not_found(*f);
      places.push_back({begin, end, f});
    }
    std::sort(places.begin(), places.end(),
              [](const Place& a, const Place& b) { return a.value_begin < b.value_begin; });
    size_t pos = 0;
    for (const Place& p : places) {
      put(std::string_view(json).substr(pos, p.value_begin - pos), indent);
      const absl::Status s = p.field->is_repeated()
                                 ? write_elements(m, *p.field, indent + 1)
                                 : write(m.GetReflection()->GetMessage(m, p.field), indent + 1);
      if (!s.ok()) return s;
      pos = p.value_end;
    }
    put(std::string_view(json).substr(pos), indent);
    return out_ ? absl::OkStatus() : absl::DataLossError("cannot write the JSON");
  }

  // Whether protobuf ends its JSON with a newline (it does with add_whitespace): printed
  // once, at the end, not after each piece.
  bool ends_with_newline() const { return ends_with_newline_; }

 private:
  absl::Status print(const pb::Message& message, std::string* json) {
    pb::util::JsonPrintOptions options;
    options.add_whitespace = true;
    options.always_print_primitive_fields = true;
    options.preserve_proto_field_names = true;
    if (!pb::util::MessageToJsonString(message, json, options).ok()) {
      return absl::InternalError(
          absl::StrCat("cannot print a ", message.GetDescriptor()->full_name(), " as JSON"));
    }
    ends_with_newline_ = !json->empty() && json->back() == '\n';
    if (ends_with_newline_) json->pop_back();
    return absl::OkStatus();
  }

  static absl::Status not_found(const FieldDescriptor& f) {
    return absl::InternalError(absl::StrCat("JSON of ", f.full_name(), " not where expected"));
  }

  // Well-known types and maps have JSON forms of their own: protobuf prints them whole.
  static bool printed_whole(const pb::Descriptor& type) {
    return type.file()->package() == "google.protobuf" || type.options().map_entry();
  }

  // Whether printing `m` whole would build a tree of more than about a chunk's elements at a
  // level, so that it is printed in pieces.
  bool in_pieces(const pb::Message& m) const {
    if (printed_whole(*m.GetDescriptor())) return false;
    const pb::Descriptor& type = *m.GetDescriptor();
    for (int k = 0; k < type.field_count(); ++k) {
      if (is_long(m, *type.field(k))) return true;
    }
    return false;
  }

  bool is_long(const pb::Message& m, const FieldDescriptor& f) const {
    const pb::Reflection& r = *m.GetReflection();
    const bool message = f.cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE;
    if (!f.is_repeated()) return message && r.HasField(m, &f) && in_pieces(r.GetMessage(m, &f));
    if (f.is_map()) return false;
    const int n = r.FieldSize(m, &f);
    if (n > chunk_) return true;
    for (int i = 0; message && i < n; ++i) {
      if (in_pieces(r.GetRepeatedMessage(m, &f, i))) return true;
    }
    return false;
  }

  // The long repeated field `f` of `m` as a JSON array, `indent` spaces further in than
  // protobuf's own lines at its depth: runs of up to a chunk of elements printed by protobuf
  // through a message that holds only them, and elements that are long themselves in pieces.
  absl::Status write_elements(const pb::Message& m, const FieldDescriptor& f, int indent) {
    const pb::Reflection& r = *m.GetReflection();
    const bool message = f.cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE;
    const int n = r.FieldSize(m, &f);
    out_ << '[';
    for (int i = 0; i < n;) {
      if (i > 0) out_ << ',';
      if (message && in_pieces(r.GetRepeatedMessage(m, &f, i))) {
        out_ << '\n' << std::string(static_cast<size_t>(indent + 1), ' ');
        if (absl::Status s = write(r.GetRepeatedMessage(m, &f, i), indent + 1); !s.ok()) return s;
        ++i;
        continue;
      }
      const std::unique_ptr<pb::Message> run(m.New());
      int j = i;
      for (; j < n && j - i < chunk_; ++j) {
        if (message && in_pieces(r.GetRepeatedMessage(m, &f, j))) break;
        copy_value(m, f, j, *run);
      }
      std::string json;
      if (absl::Status s = print(*run, &json); !s.ok()) return s;
      // The run's elements: the lines after "[" down to the first "]" at the field's depth
      // (deeper lines are indented further, and strings hold no raw newlines).
      const std::string key = absl::StrCat("\n \"", f.name(), "\": [");
      const size_t at = json.find(key);
      const size_t end = at == std::string::npos ? at : json.find("\n ]", at + key.size());
      if (end == std::string::npos) return not_found(f);
      put(std::string_view(json).substr(at + key.size(), end - at - key.size()), indent - 1);
      i = j;
    }
    out_ << '\n' << std::string(static_cast<size_t>(indent), ' ') << ']';
    return absl::OkStatus();
  }

  // `text` with `indent` more spaces after each newline.
  void put(std::string_view text, int indent) {
    if (indent <= 0) {
      out_ << text;
      return;
    }
    const std::string newline = absl::StrCat("\n", std::string(static_cast<size_t>(indent), ' '));
    out_ << absl::StrReplaceAll(absl::string_view(text.data(), text.size()), {{"\n", newline}});
  }

  std::ostream& out_;
  const int chunk_;
  bool ends_with_newline_ = false;
};

}  // namespace

absl::Status write_message_json(const pb::Message& message, std::ostream& out, int chunk) {
  JsonStreamer streamer(out, chunk);
  if (absl::Status s = streamer.write(message, 0); !s.ok()) return s;
  if (streamer.ends_with_newline()) out << '\n';
  return out ? absl::OkStatus() : absl::DataLossError("cannot write the JSON");
}

}  // namespace luxbound::api
