// Recursive-descent parser for VRML97 (ISO/IEC 14772-1 clause 5) and the X3D classic encoding
// (ISO/IEC 19776-2) over the Lexer, writing into a ParserTarget. It checks fields against
// NodeTypes and ROUTEs against field types, and goes on after recoverable errors: an unknown
// node or field is a warning and is skipped; an error inside a node skips to that node's
// closing brace. Only a bad header, a lexer limit or a ParserLimits limit stops the parse.
//
// PROTO and EXTERNPROTO declare node types (scoped like DEF names); instances parse against
// the interface and IS connections are passed on. Expansion is not done here.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "lumo/core/Error.h"
#include "lumo/scene/FieldValue.h"
#include "lumo/scene/Lexer.h"
#include "lumo/scene/NodeTypes.h"
#include "lumo/scene/ParserTarget.h"

namespace lumo::scene {

struct ParserLimits {
    // Deepest nesting of nodes (and PROTO bodies); the parser recurses once per level.
    int maxDepth = 256;
    // Most nodes (and PROTO, Script types) in one file.
    std::uint64_t maxNodes = std::uint64_t{1} << 26;
    // After this many errors the parse stops.
    int maxErrors = 1000;
    // Most diagnostics kept in ParseResult (all are counted).
    std::size_t maxDiagnostics = 1000;
    FieldLimits field;
};

struct Diagnostic {
    enum class Severity { Warning, Error };
    Severity severity = Severity::Error;
    SourceLocation location;
    std::string message;
    // "file:line:col: message" for errors, "file:line:col: warning: message" for warnings.
    std::string str() const;
};

struct ParseResult {
    Variant variant = Variant::Vrml97;
    std::vector<Diagnostic> diagnostics;
    int warnings = 0;
    int errors = 0;
    // The parse stopped early (bad header, a limit, a lexer error the parser cannot skip).
    bool fatal = false;
    // Owns the PROTO/EXTERNPROTO types and the per-instance Script types the target saw.
    std::vector<std::unique_ptr<NodeType>> declaredTypes;

    bool ok() const { return errors == 0; }
};

// Parses `text`; `fileName` prefixes every location.
ParseResult parseVrml(std::string_view text, const std::string& fileName, ParserTarget& target,
                      const ParserLimits& limits = {});

// Loads the file with loadSceneText (gzip, BOM) and parses it; the path as given names the
// file in diagnostics. Throws lumo::Error when the file cannot be read or inflated.
ParseResult parseVrmlFile(const std::filesystem::path& path, ParserTarget& target,
                          const ParserLimits& limits = {});

}  // namespace lumo::scene
