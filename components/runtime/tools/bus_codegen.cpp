// aras-bus-codegen: idl/bus.yaml -> the typed topic header, the topics' Fast DDS QoS profiles and
// the README's bus table. Runs at build time; a bad table is a one-line "file: key: problem" error
// and exit code 2, so the build stops there instead of producing a bus that disagrees with itself.
//   aras-bus-codegen BUS_YAML IDL_DIR OUT_HEADER OUT_INSTANCES_HEADER OUT_FIELDS_HEADER
//                    OUT_TYPES_SOURCE OUT_XML OUT_MARKDOWN
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

struct TableError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct QosClassRow {
  std::string name, about, reliability, durability;
  int depth = 1;
};

struct TopicRow {
  std::string topic, constant, type, idl, key, producer, rate_note, qos;
  std::string key_type;                  // IDL type of the @key member
  std::vector<std::string> enumerators;  // when that type is an enum of the same file
  double rate = 0.0;                     // [Hz]
  double deadline = 0.0;                 // [s], 0 = none
};

struct Table {
  double lease = 0.0;         // [s]
  double announcement = 0.0;  // [s]
  std::vector<QosClassRow> classes;
  std::vector<TopicRow> topics;
};

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  std::string text(const YAML::Node& node, const std::string& key, const std::string& where,
                   bool required = true) const {
    const YAML::Node value = node[key];
    if (!value) {
      if (required) fail(where + "." + key, "missing");
      return "";
    }
    if (!value.IsScalar()) fail(where + "." + key, "not a single value");
    return value.Scalar();
  }
  double number(const YAML::Node& node, const std::string& key, const std::string& where,
                double min, double max, bool required = true) const {
    const std::string value = text(node, key, where, required);
    if (value.empty()) return 0.0;
    std::size_t used = 0;
    double parsed = 0.0;
    try {
      parsed = std::stod(value, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != value.size() || !std::isfinite(parsed)) fail(where + "." + key, "not a number");
    if (parsed < min || parsed > max) {
      fail(where + "." + key, value + " outside [" + format(min) + ", " + format(max) + "]");
    }
    return parsed;
  }
  void only(const YAML::Node& node, const std::set<std::string>& keys,
            const std::string& where) const {
    if (!node.IsMap()) fail(where, "not a mapping");
    for (const auto& entry : node) {
      const std::string key = entry.first.Scalar();
      if (!keys.count(key)) fail(where + "." + key, "unknown key");
    }
  }
  [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
    throw TableError(file_ + ": " + key + ": " + problem);
  }
  static std::string format(double value) {
    std::ostringstream out;
    out << value;
    return out.str();
  }

 private:
  std::string file_;
};

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw TableError(path + ": cannot read");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The enumerators of `enum name { ... }` in IDL text, in order; empty when there is none.
std::vector<std::string> enumerators(const std::string& idl, const std::string& name) {
  std::smatch body;
  if (!std::regex_search(idl, body, std::regex("\\benum\\s+" + name + "\\s*\\{([^}]*)\\}")))
    return {};
  const std::string text = std::regex_replace(body[1].str(), std::regex("//[^\\n]*"), "");
  std::vector<std::string> out;
  const std::regex word("\\b[A-Za-z_]\\w*\\b");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), word); it != std::sregex_iterator();
       ++it) {
    out.push_back(it->str());
  }
  return out;
}

// A scalar member of an IDL struct (runtime::FieldInfo).
struct Member {
  std::string name, idl_type, cpp_type, kind;  // kind: kReal, kInteger, kBoolean, kEnumeration
  std::string minimum, maximum;                // C++ expressions
  std::vector<std::string> enumerators;
};

// `name`'s enumerators in `file` or in a file it includes, in order; empty when it is no enum.
std::vector<std::string> find_enum(const std::string& idl_dir, const std::string& file,
                                   const std::string& name, std::set<std::string>& seen) {
  if (!seen.insert(file).second) return {};
  const std::string text = read_file(idl_dir + "/" + file);
  std::vector<std::string> found = enumerators(text, name);
  if (!found.empty()) {
    if (text.find("@value") != std::string::npos)
      throw TableError(file +
                       ": @value enumerators are not supported (an enum's value is its index)");
    return found;
  }
  const std::regex include("#include\\s+\"([^\"]+)\"");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), include);
       it != std::sregex_iterator(); ++it) {
    found = find_enum(idl_dir, (*it)[1].str(), name, seen);
    if (!found.empty()) return found;
  }
  return {};
}

// Numbers, booleans and enums of `type`: what configuration can map field by field. Strings,
// sequences, arrays and nested structs (the Header) are left out.
std::vector<Member> scalar_members(const std::string& idl_dir, const std::string& file,
                                   const std::string& type) {
  const std::string idl = read_file(idl_dir + "/" + file);
  std::smatch body;
  if (!std::regex_search(idl, body, std::regex("\\bstruct\\s+" + type + "\\s*\\{([^}]*)\\}")))
    throw TableError(file + ": no struct " + type);
  const std::string text = std::regex_replace(body[1].str(), std::regex("//[^\\n]*"), "");
  struct Scalar {
    const char* cpp;
    const char* kind;
    const char* minimum;
    const char* maximum;
  };
  const std::map<std::string, Scalar> scalars = {
      {"double", {"double", "kReal", "-fields_detail::kInf", "fields_detail::kInf"}},
      {"float", {"float", "kReal", "-fields_detail::kInf", "fields_detail::kInf"}},
      {"boolean", {"bool", "kBoolean", "0.0", "1.0"}},
      {"octet", {"std::uint8_t", "kInteger", "0.0", "255.0"}},
      {"short", {"std::int16_t", "kInteger", "-32768.0", "32767.0"}},
      {"unsigned short", {"std::uint16_t", "kInteger", "0.0", "65535.0"}},
      {"long", {"std::int32_t", "kInteger", "-2147483648.0", "2147483647.0"}},
      {"unsigned long", {"std::uint32_t", "kInteger", "0.0", "4294967295.0"}},
      // Beyond 2^53 a double no longer holds every integer: the range stops there.
      {"long long", {"std::int64_t", "kInteger", "-9007199254740992.0", "9007199254740992.0"}},
      {"unsigned long long", {"std::uint64_t", "kInteger", "0.0", "9007199254740992.0"}},
  };
  const std::regex member(
      "(?:@key\\s+)?((?:unsigned\\s+)?long\\s+long|(?:unsigned\\s+)?long|(?:unsigned\\s+)?short|"
      "sequence\\s*<[^;]*>|[A-Za-z_]\\w*)\\s+([A-Za-z_]\\w*)\\s*(\\[[^\\]]*\\])?\\s*;");
  std::vector<Member> out;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), member);
       it != std::sregex_iterator(); ++it) {
    if ((*it)[3].matched) continue;  // an array
    Member m;
    m.idl_type = std::regex_replace((*it)[1].str(), std::regex("\\s+"), " ");
    m.name = (*it)[2].str();
    if (const auto scalar = scalars.find(m.idl_type); scalar != scalars.end()) {
      m.cpp_type = scalar->second.cpp;
      m.kind = scalar->second.kind;
      m.minimum = scalar->second.minimum;
      m.maximum = scalar->second.maximum;
    } else {
      std::set<std::string> seen;
      m.enumerators = find_enum(idl_dir, file, m.idl_type, seen);
      if (m.enumerators.empty()) continue;  // a struct, string or sequence
      m.cpp_type = "msg::" + m.idl_type;
      m.kind = "kEnumeration";
      m.minimum = "0.0";
      m.maximum = std::to_string(m.enumerators.size() - 1) + ".0";
    }
    out.push_back(std::move(m));
  }
  return out;
}

Table load_table(const std::string& file, const std::string& idl_dir) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::Exception& e) {
    throw TableError(file + ": " + e.what());
  }
  const Reader r(file);
  r.only(root, {"liveliness", "qos_classes", "topics"}, "bus");
  Table table;
  const YAML::Node liveliness = root["liveliness"];
  r.only(liveliness, {"lease_duration", "announcement_period"}, "liveliness");
  table.lease = r.number(liveliness, "lease_duration", "liveliness", 0.01, 60.0);
  table.announcement =
      r.number(liveliness, "announcement_period", "liveliness", 0.001, table.lease);

  // The C++ side knows exactly these classes (runtime::QosClass).
  const std::vector<std::string> known = {"periodic", "event", "health"};
  const YAML::Node classes = root["qos_classes"];
  r.only(classes, {known.begin(), known.end()}, "qos_classes");
  for (const std::string& name : known) {
    const std::string where = "qos_classes." + name;
    if (!classes[name]) r.fail(where, "missing");
    r.only(classes[name], {"about", "reliability", "durability", "depth"}, where);
    QosClassRow row;
    row.name = name;
    row.about = r.text(classes[name], "about", where);
    row.reliability = r.text(classes[name], "reliability", where);
    if (row.reliability != "BEST_EFFORT" && row.reliability != "RELIABLE") {
      r.fail(where + ".reliability", "'" + row.reliability + "' is not BEST_EFFORT or RELIABLE");
    }
    row.durability = r.text(classes[name], "durability", where);
    if (row.durability != "VOLATILE" && row.durability != "TRANSIENT_LOCAL") {
      r.fail(where + ".durability", "'" + row.durability + "' is not VOLATILE or TRANSIENT_LOCAL");
    }
    row.depth = static_cast<int>(r.number(classes[name], "depth", where, 1, 1000));
    table.classes.push_back(row);
  }

  const YAML::Node topics = root["topics"];
  if (!topics || !topics.IsSequence() || topics.size() == 0) r.fail("topics", "not a list");
  std::map<std::string, std::string> idl_text;
  std::set<std::string> names, constants;
  const std::regex constant_form("k[A-Z][A-Za-z0-9]*");
  for (std::size_t i = 0; i < topics.size(); ++i) {
    const YAML::Node t = topics[i];
    std::string where = "topics[" + std::to_string(i) + "]";
    r.only(t,
           {"topic", "constant", "type", "idl", "key", "producer", "rate", "rate_note", "qos",
            "deadline"},
           where);
    TopicRow row;
    row.topic = r.text(t, "topic", where);
    where = "topics." + row.topic;
    if (row.topic.rfind("aras/", 0) != 0) r.fail(where, "topic names start with aras/");
    if (!names.insert(row.topic).second) r.fail(where, "listed twice");
    row.constant = r.text(t, "constant", where);
    if (!std::regex_match(row.constant, constant_form)) {
      r.fail(where + ".constant", "'" + row.constant + "' is not of the form kName");
    }
    if (!constants.insert(row.constant).second) r.fail(where + ".constant", "used twice");
    row.type = r.text(t, "type", where);
    row.idl = r.text(t, "idl", where);
    if (!idl_text.count(row.idl)) idl_text[row.idl] = read_file(idl_dir + "/" + row.idl);
    if (!std::regex_search(idl_text[row.idl], std::regex("\\bstruct\\s+" + row.type + "\\s*\\{"))) {
      r.fail(where + ".type", "no struct " + row.type + " in " + idl_dir + "/" + row.idl);
    }
    row.key = r.text(t, "key", where, false);
    if (!row.key.empty()) {
      std::smatch member;
      if (!std::regex_search(idl_text[row.idl], member,
                             std::regex("@key\\s+(\\w+)\\s+" + row.key + "\\s*;"))) {
        r.fail(where + ".key", "no @key member " + row.key + " in " + row.idl);
      }
      row.key_type = member[1];
      row.enumerators = enumerators(idl_text[row.idl], row.key_type);
      if (row.key_type != "string" && row.enumerators.empty()) {
        r.fail(where + ".key", row.key_type + ": keys are strings or enums of " + row.idl);
      }
    }
    row.producer = r.text(t, "producer", where);
    row.rate = r.number(t, "rate", where, 0.0, 100000.0);
    row.rate_note = r.text(t, "rate_note", where, false);
    row.qos = r.text(t, "qos", where);
    if (std::find(known.begin(), known.end(), row.qos) == known.end()) {
      r.fail(where + ".qos", "'" + row.qos + "' is not periodic, event or health");
    }
    row.deadline = r.number(t, "deadline", where, 0.001, 3600.0, false);
    table.topics.push_back(row);
  }
  return table;
}

const QosClassRow& class_of(const Table& table, const std::string& name) {
  for (const auto& c : table.classes) {
    if (c.name == name) return c;
  }
  throw TableError("no QoS class " + name);
}

std::string qos_enum(const std::string& name) {
  if (name == "periodic") return "kPeriodic";
  if (name == "event") return "kEvent";
  return "kHealth";
}

// The FieldInfo initializer of a member.
std::string field_info(const Member& m) {
  const std::string enums = m.enumerators.empty() ? "nullptr, 0"
                                                  : "k" + m.idl_type + "Enumerators, " +
                                                        std::to_string(m.enumerators.size());
  return "{\"" + m.name + "\", \"" + m.idl_type + "\", runtime::FieldKind::" + m.kind + ", " +
         m.minimum + ", " + m.maximum + ", " + enums + "}";
}

std::string header(const Table& table, const std::string& idl_dir) {
  std::ostringstream out;
  out << "// Generated by aras-bus-codegen from idl/bus.yaml: edit that file, not this one.\n"
         "#pragma once\n\n#include <array>\n#include <limits>\n\n"
         "#include \"aras/runtime/bus.hpp\"\n\n"
         "namespace aras::msg {\n";
  std::set<std::string> declared;
  for (const auto& t : table.topics) {
    if (declared.insert(t.type).second) out << "class " << t.type << "PubSubType;\n";
  }
  out << "}  // namespace aras::msg\n\nnamespace aras::bus {\n\n"
         "namespace fields_detail {\n"
         "inline constexpr double kInf = std::numeric_limits<double>::infinity();\n";
  // Per type its scalar members (runtime::FieldInfo), in IDL order; the enumerators once.
  std::set<std::string> enums, types;
  for (const auto& t : table.topics) {
    if (!types.insert(t.type).second) continue;
    const std::vector<Member> members = scalar_members(idl_dir, t.idl, t.type);
    for (const Member& m : members) {
      if (m.enumerators.empty() || !enums.insert(m.idl_type).second) continue;
      out << "inline constexpr std::string_view k" << m.idl_type << "Enumerators[] = {";
      for (std::size_t i = 0; i < m.enumerators.size(); ++i)
        out << (i ? ", " : "") << "\"" << m.enumerators[i] << "\"";
      out << "};\n";
    }
    out << "inline constexpr std::array<runtime::FieldInfo, " << members.size() << "> k" << t.type
        << "Fields{{\n";
    for (const Member& m : members) out << "    " << field_info(m) << ",\n";
    out << "}};\n";
  }
  out << "}  // namespace fields_detail\n\n"
      << "inline constexpr std::array<runtime::TopicInfo, " << table.topics.size()
      << "> kTopics{{\n";
  for (const auto& t : table.topics) {
    out << "    {\"" << t.topic << "\", \"aras::msg::" << t.type << "\", \"" << t.idl << "\", \""
        << t.key << "\", \"" << t.producer << "\", " << Reader::format(t.rate)
        << ", runtime::QosClass::" << qos_enum(t.qos) << ", " << Reader::format(t.deadline)
        << ", fields_detail::k" << t.type << "Fields.data(), fields_detail::k" << t.type
        << "Fields.size()},\n";
  }
  out << "}};\n\n";
  for (std::size_t i = 0; i < table.topics.size(); ++i) {
    const auto& t = table.topics[i];
    out << "// " << t.topic << "\ninline constexpr runtime::Topic<msg::" << t.type << "PubSubType> "
        << t.constant << "{&kTopics[" << i << "]};\n";
  }
  out << "\n}  // namespace aras::bus\n";
  return out.str();
}

// aras/bus/instances.hpp: the instance a sample belongs to, as text (its @key member's value,
// enumerators by name), for readers that judge each instance of a keyed topic on its own. Needs
// the generated types, so it is a header of its own for the DDS side.
std::string instances(const Table& table) {
  std::ostringstream out;
  out << "// Generated by aras-bus-codegen from idl/bus.yaml: edit that file, not this one.\n"
         "#pragma once\n\n#include <string>\n\n";
  std::set<std::string> included;
  for (const auto& t : table.topics) {
    const std::string file = t.idl.substr(0, t.idl.find('.'));
    if (!t.key.empty() && included.insert(file).second) {
      out << "#include \"aras/msg/" << file << ".h\"\n";
    }
  }
  out << "\nnamespace aras::bus {\n\n"
         "// Unkeyed topics have one instance, named by the empty string.\n"
         "template <class Sample>\nstd::string instance_of(const Sample&) {\n  return {};\n}\n";
  for (const auto& t : table.topics) {
    if (t.key.empty()) continue;
    out << "\n// " << t.topic << ", keyed by " << t.key << "\n"
        << "inline std::string instance_of(const msg::" << t.type << "& sample) {\n";
    if (t.enumerators.empty()) {
      out << "  return sample." << t.key << "();\n}\n";
      continue;
    }
    out << "  switch (sample." << t.key << "()) {\n";
    for (const auto& e : t.enumerators)
      out << "    case msg::" << e << ":\n      return \"" << e << "\";\n";
    out << "  }\n  return std::to_string(static_cast<long long>(sample." << t.key << "()));\n}\n";
  }
  out << "\n}  // namespace aras::bus\n";
  return out.str();
}

// aras/bus/fields.hpp: per bus type the accessors of its scalar members, in the order of its
// TopicInfo::fields, and with_topic(), which hands a topic known by name to generic code as its
// typed constant. Needs the generated types, so it is a header of its own for the DDS side.
std::string fields(const Table& table, const std::string& idl_dir) {
  std::ostringstream out;
  out << "// Generated by aras-bus-codegen from idl/bus.yaml and idl/: edit those, not this.\n"
         "#pragma once\n\n#include <array>\n#include <cstdint>\n#include <string_view>\n\n"
         "#include \"aras/runtime/bus.hpp\"\n#include \"aras/runtime/fields.hpp\"\n";
  std::set<std::string> files;
  for (const auto& t : table.topics) {
    const std::string file = t.idl.substr(0, t.idl.find('.'));
    if (files.insert(file).second) out << "#include \"aras/msg/" << file << "PubSubTypes.h\"\n";
  }
  out << "\nnamespace aras::bus {\n\n"
         "// Defined for every type of the bus: kAll[i] reads and writes the member described by\n"
         "// TopicInfo::fields[i] of its topics.\n"
         "template <class Sample>\nstruct Fields;\n";
  std::set<std::string> types;
  for (const auto& t : table.topics) {
    if (!types.insert(t.type).second) continue;
    const std::vector<Member> members = scalar_members(idl_dir, t.idl, t.type);
    const std::string sample = "msg::" + t.type;
    out << "\ntemplate <>\nstruct Fields<" << sample << "> {\n"
        << "  static inline const std::array<runtime::FieldAccess<" << sample << ">, "
        << members.size() << "> kAll{{\n";
    for (std::size_t i = 0; i < members.size(); ++i) {
      const Member& m = members[i];
      const std::string value = m.kind == "kBoolean" ? "v != 0.0"
                                : m.kind == "kEnumeration"
                                    ? "static_cast<" + m.cpp_type + ">(static_cast<int>(v))"
                                    : "static_cast<" + m.cpp_type + ">(v)";
      out << "      {&fields_detail::k" << t.type << "Fields[" << i << "],\n"
          << "       [](" << sample << "& s, double v) { s." << m.name << "(" << value << "); },\n"
          << "       [](const " << sample << "& s) { return static_cast<double>(s." << m.name
          << "()); }},\n";
    }
    out << "  }};\n};\n";
  }
  out << "\n// Calls f(constant) with the typed constant of `topic` (aras::bus::kImu ...); false "
         "when\n// `topic` is no bus topic.\ntemplate <class F>\nbool with_topic(std::string_view "
         "topic, F&& f) {\n";
  for (const auto& t : table.topics) {
    out << "  if (topic == " << t.constant << ".name()) {\n    f(" << t.constant
        << ");\n    return true;\n  }\n";
  }
  out << "  return false;\n}\n\n}  // namespace aras::bus\n";
  return out.str();
}

// aras/bus/types.cpp: per topic its fastddsgen type, for untyped endpoints (recorder,
// replayer) that know a topic only by name; and the text of every IDL file, for their schemas.
std::string types(const Table& table, const std::string& idl_dir) {
  std::ostringstream out;
  out << "// Generated by aras-bus-codegen from idl/bus.yaml: edit that file, not this one.\n"
         "#include \"aras/runtime/serialized.hpp\"\n\n";
  std::set<std::string> files;
  for (const auto& t : table.topics) {
    const std::string file = t.idl.substr(0, t.idl.find('.'));
    if (files.insert(t.idl).second) out << "#include \"aras/msg/" << file << "PubSubTypes.h\"\n";
  }
  out << "\nnamespace aras::runtime {\n\nnamespace {\n\n"
         "const BusType kTypes[] = {\n";
  for (const auto& t : table.topics) {
    out << "    {\"" << t.topic << "\", &make_type<msg::" << t.type
        << "PubSubType>, &header_of<msg::" << t.type << "PubSubType>},\n";
  }
  out << "};\n\n// Each file's text as idl/ holds it.\nconst std::pair<std::string_view, "
         "std::string_view> "
         "kIdl[] = {\n";
  // Every file of idl/, not only those with topics: their includes (common.idl) are schemas too.
  std::vector<std::string> all;
  for (const auto& t : table.topics) all.push_back(t.idl);
  all.push_back("common.idl");
  std::set<std::string> written;
  for (const auto& file : all) {
    if (!written.insert(file).second) continue;
    out << "    {\"" << file << "\", R\"aras_idl(" << read_file(idl_dir + "/" + file)
        << ")aras_idl\"},\n";
  }
  out << "};\n\n}  // namespace\n\n"
         "const BusType* find_bus_type(std::string_view topic) {\n"
         "  for (const auto& type : kTypes) {\n    if (type.topic == topic) return &type;\n  }\n"
         "  return nullptr;\n}\n\n"
         "std::string_view idl_text(std::string_view file) {\n"
         "  for (const auto& [name, text] : kIdl) {\n    if (name == file) return text;\n  }\n"
         "  return {};\n}\n\n}  // namespace aras::runtime\n";
  return out.str();
}

std::string duration(double seconds) {
  const auto ns = static_cast<long long>(std::llround(seconds * 1e9));
  return "<sec>" + std::to_string(ns / 1000000000) + "</sec><nanosec>" +
         std::to_string(ns % 1000000000) + "</nanosec>";
}

std::string profiles(const Table& table) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<!-- Generated by aras-bus-codegen from idl/bus.yaml: edit that file, not this one.\n"
         "     One data_writer and one data_reader profile per bus topic, named after the topic;\n"
         "     the participant and its transports are in aras_profiles.xml. -->\n"
         "<dds xmlns=\"http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles\">\n  <profiles>\n";
  for (const auto& t : table.topics) {
    const QosClassRow& c = class_of(table, t.qos);
    out << "\n    <!-- " << t.topic << ": " << t.qos << ", " << Reader::format(t.rate)
        << " Hz, from " << t.producer << " -->\n";
    for (const std::string kind : {"data_writer", "data_reader"}) {
      out << "    <" << kind << " profile_name=\"" << t.topic << "\">\n"
          << "      <topic><historyQos><kind>KEEP_LAST</kind><depth>" << c.depth
          << "</depth></historyQos></topic>\n      <qos>\n"
          << "        <reliability><kind>" << c.reliability << "</kind></reliability>\n"
          << "        <durability><kind>" << c.durability << "</kind></durability>\n";
      if (t.deadline > 0.0) {
        out << "        <deadline><period>" << duration(t.deadline) << "</period></deadline>\n";
      }
      out << "        <liveliness><kind>AUTOMATIC</kind><lease_duration>" << duration(table.lease)
          << "</lease_duration>";
      if (kind == "data_writer") {
        out << "<announcement_period>" << duration(table.announcement) << "</announcement_period>";
      }
      out << "</liveliness>\n      </qos>\n    </" << kind << ">\n";
    }
  }
  out << "  </profiles>\n</dds>\n";
  return out.str();
}

std::string markdown(const Table& table) {
  std::ostringstream out;
  out << "| topic | type (idl/) | producer | rate | QoS class | deadline |\n"
         "|---|---|---|---|---|---|\n";
  for (const auto& t : table.topics) {
    out << "| `" << t.topic << "` | `" << t.type << "` (" << t.idl << ")";
    if (!t.key.empty()) out << ", keyed by `" << t.key << "`";
    out << " | " << t.producer << " | ";
    out << (t.rate > 0.0 ? Reader::format(t.rate) + " Hz" : std::string("—"));
    if (!t.rate_note.empty()) out << (t.rate > 0.0 ? " " : "") << "(" << t.rate_note << ")";
    out << " | " << t.qos << " | ";
    out << (t.deadline > 0.0 ? Reader::format(t.deadline * 1000.0) + " ms" : std::string("—"))
        << " |\n";
  }
  return out.str();
}

// Writes only when the content changed, so that an unchanged table rebuilds nothing.
void write_if_changed(const std::string& path, const std::string& content) {
  {
    std::ifstream in(path);
    std::stringstream old;
    if (in) old << in.rdbuf();
    if (in && old.str() == content) return;
  }
  std::ofstream out(path);
  if (!(out << content)) throw TableError(path + ": cannot write");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 9) {
    std::fprintf(stderr,
                 "usage: aras-bus-codegen BUS_YAML IDL_DIR OUT_HEADER OUT_INSTANCES_HEADER "
                 "OUT_FIELDS_HEADER OUT_TYPES_SOURCE OUT_XML OUT_MARKDOWN\n");
    return 2;
  }
  try {
    const Table table = load_table(argv[1], argv[2]);
    write_if_changed(argv[3], header(table, argv[2]));
    write_if_changed(argv[4], instances(table));
    write_if_changed(argv[5], fields(table, argv[2]));
    write_if_changed(argv[6], types(table, argv[2]));
    write_if_changed(argv[7], profiles(table));
    write_if_changed(argv[8], markdown(table));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "aras-bus-codegen: %s\n", e.what());
    return 2;
  }
  return 0;
}
