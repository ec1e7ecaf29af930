// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace twinmcs
{
    /**
     * One node of a parsed YAML document (private to the io component). Aliased nodes are shared, never
     * copied, and an alias can only name a finished node, so the document is a finite DAG, never cyclic.
     */
    struct YamlValue
    {
        /** The node kinds. */
        enum class Kind
        {
            Null,
            Scalar,
            Sequence,
            Map
        };

        /** How a scalar was written. */
        enum class Style : unsigned char
        {
            Plain,      // no quotes, no tag
            Quoted,     // single or double quotes, no tag
            NumberTag,  // an explicit !!int or !!float tag
            OtherTag    // any other explicit tag
        };

        Kind kind{Kind::Null};
        /** How the scalar was written (Scalar only). */
        Style style{Style::Plain};
        /** The scalar's text (Scalar only). */
        std::string scalar;
        /** Sequence items, or a mapping's keys and values alternating (key 0, value 0, key 1, ...). */
        std::vector<std::shared_ptr<const YamlValue>> items;
    };

    /**
     * Screens `text` (size, encoding, nesting depth, flow collection length) before any YAML parser sees
     * it, then parses its one document into a YamlValue tree, counting alias expansion.
     *
     * @param text the whole file; @param sourceName the file name for messages.
     * @throws ScenarioError with an empty key path if the text is too large, not UTF-8 text, nested too
     *         deeply, not YAML, empty, more than one document, or too large once aliases are expanded.
     */
    std::shared_ptr<const YamlValue> parseYamlDocument(const std::string &text, const std::string &sourceName);
}  // namespace twinmcs
