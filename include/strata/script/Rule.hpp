#pragma once
/// @file Rule.hpp
/// @brief Rules such as `if(b == "water", b, a)` compiled to a function an operator calls per
/// piece: a, b, c ... are the operands' materials at the piece, a.density a property value.
/// When a rule reads no property, its result is precomputed for every combination of
/// materials (there are few), so a piece costs one table lookup.

#include "strata/core/MaterialTable.hpp"
#include "strata/script/Ast.hpp"
#include "strata/script/Value.hpp"

#include <cstdint>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace strata::script {

/// What a rule knows about one operand.
struct RuleOperand {
    const MaterialTable* materials = nullptr; ///< the operand's materials
    std::vector<std::string> properties;      ///< its property columns, in column order
};

/// The materials of a result made from several operands: the first operand's table, then
/// every material of the others not already in it (same name and code), in operand order.
struct MergedMaterials {
    MaterialTable table;                        ///< the result's materials
    std::vector<std::vector<MaterialId>> remap; ///< per operand: its id -> the result's id
};

/// Merge the operands' tables as MergedMaterials describes.
MergedMaterials mergeOperandMaterials(std::span<const MaterialTable* const> tables);

/// A compiled rule. Evaluation only reads, so many threads may call it at once.
class CompiledRule {
  public:
    /// Compile `rule` over `operands` (a, b, ... in order). Operand materials reach the result
    /// through `merged.remap`; a string result names a material of `merged.table`, added to it
    /// when new. `variables` are the script's (numbers, strings and bools used in the rule).
    /// Throws ValueError "file:line:column: ..." for a material or property that an operand
    /// does not have (suggesting the nearest) or a rule that yields no material.
    CompiledRule(const Expr& rule, std::vector<RuleOperand> operands, MergedMaterials& merged,
                 const std::map<std::string, Value>& variables);
    ~CompiledRule();
    CompiledRule(CompiledRule&&) noexcept;
    CompiledRule& operator=(CompiledRule&&) noexcept;

    /// The result material of a piece whose operands have materials `ids` (one per operand)
    /// and property values `properties` (per operand, one per column; may be empty when
    /// usesProperties() is false).
    MaterialId evaluate(std::span<const MaterialId> ids,
                        std::span<const std::span<const float>> properties = {}) const;
    /// True if the rule reads properties (then it is evaluated per piece, not precomputed).
    bool usesProperties() const;
    /// True if the results are precomputed per material combination.
    bool isTabulated() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace strata::script
