#pragma once
// Declared, validated parameters for optimizers and problems (OMPL's ParamSet idea with
// pagmo's discipline: every parameter has a type, a default, a range and a help line).

#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace junction
{
    /** A parameter name or value that was rejected; the message says what is allowed. */
    class ParamError : public std::invalid_argument
    {
    public:
        using std::invalid_argument::invalid_argument;
    };

    enum class ParamType
    {
        Real,
        Integer,
        Boolean,
        Choice,
        /** A known name (listed in `choices`, for help and suggestions) or a path to a file: any
            non-empty text is accepted here, the component resolves it (e.g. lattice's scenario). */
        NameOrPath
    };

    struct ParamSpec
    {
        std::string name;
        ParamType type;
        std::string defaultValue;
        double lower = 0.0; // inclusive range for Real and Integer
        double upper = 0.0;
        std::vector<std::string> choices; // for Choice
        std::string help;

        /** "real in [0, 2]", "integer in [4, 100000]", "one of strict|nonstrict", "true|false". */
        std::string allowed() const;
    };

    using ParamValues = std::vector<std::pair<std::string, std::string>>;

    class ParamSet
    {
    public:
        /** owner names the component in error messages ("rades: unknown parameter ..."). */
        explicit ParamSet(std::string owner = {})
          : owner_(std::move(owner))
        {
        }

        const std::string &owner() const
        {
            return owner_;
        }
        void setOwner(std::string owner)
        {
            owner_ = std::move(owner);
        }

        void declareReal(const std::string &name, double def, double lower, double upper, std::string help);
        void declareInteger(const std::string &name, std::int64_t def, std::int64_t lower, std::int64_t upper,
                            std::string help);
        void declareBoolean(const std::string &name, bool def, std::string help);
        void declareChoice(const std::string &name, const std::string &def, std::vector<std::string> choices,
                           std::string help);
        void declareNameOrPath(const std::string &name, const std::string &def, std::vector<std::string> names,
                               std::string help);

        /** Declares a parameter exactly as specified (to combine the schemas of two components). */
        void declare(ParamSpec spec);

        /** Parses and validates one value; throws ParamError naming the parameter and what is allowed. */
        void set(const std::string &name, const std::string &value);
        /** All or nothing: on error no value is changed. */
        void setAll(const ParamValues &values);

        double real(const std::string &name) const;
        std::int64_t integer(const std::string &name) const;
        bool boolean(const std::string &name) const;
        const std::string &choice(const std::string &name) const;

        bool contains(const std::string &name) const;
        /** The canonical text of a value, e.g. "0.7", "10", "true". */
        const std::string &text(const std::string &name) const;
        const std::vector<ParamSpec> &specs() const
        {
            return specs_;
        }
        /** name=value pairs in declaration order. */
        ParamValues values() const;
        /** "F=0.7,CR=0.5" */
        std::string toString() const;

    private:
        std::size_t indexOf(const std::string &name) const;
        std::size_t find(const std::string &name) const;
        std::string canonical(const ParamSpec &spec, const std::string &value) const;

        std::string owner_;
        std::vector<ParamSpec> specs_;
        std::vector<std::string> values_;
    };
} // namespace junction
