// A ParserTarget that only counts: nodes per type, DEF, USE, PROTO, EXTERNPROTO, ROUTE and IS.
// `lumo parse` prints it; tests compare it with the corpus's SOURCES.md.
#pragma once

#include <map>
#include <string>

#include "lumo/scene/ParserTarget.h"

namespace lumo::scene {

struct NodeStatistics {
    // By type name; PROTO instances as "proto:Name" (SOURCES.md's notation). Nodes inside PROTO
    // bodies count too; nodes in PROTO interface defaults do not (the parser keeps them back).
    std::map<std::string, int> nodesByType;
    int nodes = 0;
    int defs = 0;
    int uses = 0;
    int protos = 0;
    int externProtos = 0;
    int routes = 0;
    int isConnections = 0;
    int maxDepth = 0;

    // One line per count, then "TypeName count" lines, most frequent first.
    std::string text() const;
    // {"nodes":..,"def":..,...,"types":{"Transform":3,...}}
    std::string json() const;
};

class NodeCounter final : public ParserTarget {
public:
    const NodeStatistics& statistics() const { return stats_; }

    void beginNode(const NodeType& type, std::string_view defName,
                   const SourceLocation& location) override;
    void field(const FieldSpec&, const FieldValue&, const SourceLocation&) override {}
    void endNode() override { --depth_; }
    void use(std::string_view name, const SourceLocation& location) override;
    void route(std::string_view from, const FieldSpec& fromField, std::string_view to,
               const FieldSpec& toField, const SourceLocation& location) override;
    void isConnection(const FieldSpec& field, const FieldSpec& protoField,
                      const SourceLocation& location) override;
    void protoDeclaration(const NodeType& proto, const SourceLocation& location) override;
    void externProtoDeclaration(const NodeType& proto, const std::vector<std::string>& urls,
                                const SourceLocation& location) override;

private:
    NodeStatistics stats_;
    int depth_ = 0;
};

}  // namespace lumo::scene
