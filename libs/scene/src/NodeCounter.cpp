#include "lumo/scene/NodeCounter.h"

#include <algorithm>
#include <utility>
#include <vector>

#include "lumo/core/JsonWriter.h"

namespace lumo::scene {
namespace {

std::vector<std::pair<std::string, int>> byFrequency(const std::map<std::string, int>& counts) {
    std::vector<std::pair<std::string, int>> sorted(counts.begin(), counts.end());
    std::stable_sort(sorted.begin(), sorted.end(),
                     [](const auto& a, const auto& b) { return a.second > b.second; });
    return sorted;
}

}  // namespace

void NodeCounter::beginNode(const NodeType& type, std::string_view defName, const SourceLocation&) {
    ++stats_.nodes;
    stats_.defs += !defName.empty();
    ++stats_.nodesByType[type.isProto ? "proto:" + type.name : type.name];
    stats_.maxDepth = std::max(stats_.maxDepth, ++depth_);
}

void NodeCounter::use(std::string_view, const SourceLocation&) {
    ++stats_.uses;
}

void NodeCounter::route(std::string_view, const FieldSpec&, std::string_view, const FieldSpec&,
                        const SourceLocation&) {
    ++stats_.routes;
}

void NodeCounter::isConnection(const FieldSpec&, const FieldSpec&, const SourceLocation&) {
    ++stats_.isConnections;
}

void NodeCounter::protoDeclaration(const NodeType&, const SourceLocation&) {
    ++stats_.protos;
}

void NodeCounter::externProtoDeclaration(const NodeType&, const std::vector<std::string>&,
                                         const SourceLocation&) {
    ++stats_.externProtos;
}

std::string NodeStatistics::text() const {
    std::string out;
    const auto line = [&](const char* name, int value) {
        out += name;
        out.append(14 - std::min<std::size_t>(13, std::char_traits<char>::length(name)), ' ');
        out += std::to_string(value) + "\n";
    };
    line("nodes", nodes);
    line("DEF", defs);
    line("USE", uses);
    line("PROTO", protos);
    line("EXTERNPROTO", externProtos);
    line("ROUTE", routes);
    line("IS", isConnections);
    line("depth", maxDepth);
    for (const auto& [name, count] : byFrequency(nodesByType))
        out += "  " + name + " " + std::to_string(count) + "\n";
    return out;
}

std::string NodeStatistics::json() const {
    JsonWriter json;
    json.beginObject();
    json.key("nodes").value(nodes);
    json.key("def").value(defs);
    json.key("use").value(uses);
    json.key("proto").value(protos);
    json.key("externproto").value(externProtos);
    json.key("route").value(routes);
    json.key("is").value(isConnections);
    json.key("depth").value(maxDepth);
    json.key("types").beginObject();
    for (const auto& [name, count] : byFrequency(nodesByType)) json.key(name).value(count);
    json.endObject();
    json.endObject();
    return json.str();
}

}  // namespace lumo::scene
