// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <stdexcept>
#include <string>

namespace twinmcs
{
    /**
     * A model value was constructed from an invalid argument.
     *
     * The message is "<field>: <reason>" (for example "radius: must be positive, got -3"); field() alone
     * gives the key path relative to the value being built, so that a loader can prefix the path of that
     * value in its file ("obstacles[3]." + field()). A standard exception, so that the model needs nothing
     * but Eigen; callers that turn OMPL's exceptions into messages catch it beside ompl::Exception.
     */
    class ModelError : public std::runtime_error
    {
    public:
        /** @param field key path of the bad value, relative to the value built; @param reason why it is bad. */
        ModelError(std::string field, std::string reason);

        /** The key path of the bad value, relative to the value that was being built (may be empty). */
        const std::string &field() const
        {
            return field_;
        }

        /** Why the value is bad, without the key path. */
        const std::string &reason() const
        {
            return reason_;
        }

    private:
        std::string field_;
        std::string reason_;
    };
}  // namespace twinmcs
