// A small streaming JSON writer for machine-readable CLI output (--json). Non-finite numbers
// are written as null, since JSON has no NaN or Infinity.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace lumo {

class JsonWriter {
public:
    JsonWriter& beginObject();
    JsonWriter& endObject();
    JsonWriter& beginArray();
    JsonWriter& endArray();
    JsonWriter& key(std::string_view name);
    JsonWriter& value(std::string_view text);
    JsonWriter& value(const char* text) { return value(std::string_view(text)); }
    JsonWriter& value(double number);
    JsonWriter& value(int number);
    JsonWriter& value(bool flag);
    JsonWriter& null();

    const std::string& str() const { return out_; }

private:
    void separate();
    void writeString(std::string_view text);

    std::string out_;
    std::vector<bool> first_;  // per open container: no element written yet
    bool afterKey_ = false;
};

}  // namespace lumo
