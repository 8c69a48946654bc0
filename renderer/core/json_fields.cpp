#include "core/json_fields.h"

#include <climits>
#include <cmath>
#include <sstream>

namespace lookbench {
using nlohmann::json;

std::string integerText(const json& value)
{
    return value.dump();
}

bool isHugeInteger(const json& value)
{
    if (!value.is_number_float())
        return false;
    const double d = value.get<double>();
    return std::isfinite(d) && d == std::floor(d) && std::fabs(d) >= 9.2e18;
}

long long integerValue(const json& value)
{
    if (value.is_number_unsigned() && value.get<unsigned long long>() > (unsigned long long)LLONG_MAX)
        return LLONG_MAX;
    return value.get<long long>();
}

const json* ObjectReader::take(const std::string& key)
{
    const auto it = m_object.find(key);
    if (it == m_object.end())
        return nullptr;
    m_rest.erase(key);
    return &*it;
}

void ObjectReader::number(const std::string& key, float& out, double min, double max)
{
    if (const json* v = take(key))
        out = checkedNumber(*v, field(key), min, max);
}

void ObjectReader::integer(const std::string& key, int& out, int min, int max)
{
    const json* v = take(key);
    if (!v)
        return;
    if (isHugeInteger(*v))
        throw FieldError{field(key), "must be in [" + std::to_string(min) + ", " + std::to_string(max) +
                                         "], got an integer beyond 64 bits"};
    if (!v->is_number_integer())
        throw FieldError{field(key), "expected an integer, got " + jsonTypeName(*v)};
    const long long value = integerValue(*v);
    if (value < min || value > max)
        throw FieldError{field(key), "must be in [" + std::to_string(min) + ", " + std::to_string(max) + "], got " +
                                         integerText(*v)};
    out = int(value);
}

void ObjectReader::boolean(const std::string& key, bool& out)
{
    if (const json* v = take(key)) {
        if (!v->is_boolean())
            throw FieldError{field(key), "expected a boolean, got " + jsonTypeName(*v)};
        out = v->get<bool>();
    }
}

void ObjectReader::string(const std::string& key, std::string& out)
{
    if (const json* v = take(key)) {
        if (!v->is_string())
            throw FieldError{field(key), "expected a string, got " + jsonTypeName(*v)};
        out = v->get<std::string>();
    }
}

float ObjectReader::checkedNumber(const json& v, const std::string& name, double min, double max)
{
    if (!v.is_number())
        throw FieldError{name, "expected a number, got " + jsonTypeName(v)};
    const double value = v.get<double>();
    if (!std::isfinite(value) || value < min || value > max) {
        std::ostringstream s;
        s << "must be in [" << min << ", " << max << "], got " << value;
        throw FieldError{name, s.str()};
    }
    return float(value);
}

} // namespace lookbench
