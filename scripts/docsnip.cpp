// docsnip: builds the chapter docs. A line "@snippet <path> <tag>" in a doc is replaced by the
// code between "//> tag" and "//< tag" (or "#> tag" / "#< tag") in <path>, relative to the source
// root; nested markers are dropped. Images named in the doc must exist.
//
//   docsnip --root <source dir> --out <dir> doc.md...   write the rendered docs into <dir>
//   docsnip --root <source dir> --check doc.md...       only check; exit 1 naming each broken reference
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

bool markerLine(const std::string& line, char kind, std::string* tag) {
    static const std::regex re(R"(^\s*(//|#)([<>])\s*([A-Za-z0-9_.-]+)\s*$)");
    std::smatch m;
    if (!std::regex_match(line, m, re) || m[2].str()[0] != kind) return false;
    if (tag) *tag = m[3];
    return true;
}

std::string language(const fs::path& p) {
    const std::string ext = p.extension().string();
    if (ext == ".cpp" || ext == ".hpp" || ext == ".h") return "cpp";
    if (ext == ".txt" || ext == ".cmake") return "cmake";
    if (ext == ".sh") return "bash";
    if (ext == ".json") return "json";
    return "glsl"; // shaders: .vert .frag .comp .glsl
}

// The tagged region, dedented; empty optional-like flag through `found`.
std::string extract(const fs::path& file, const std::string& tag, bool& found) {
    std::ifstream in(file);
    std::vector<std::string> lines;
    std::string line, t;
    bool inside = false;
    found = false;
    while (std::getline(in, line)) {
        if (!inside && markerLine(line, '>', &t) && t == tag) {
            inside = true;
            found = true;
            continue;
        }
        if (inside && markerLine(line, '<', &t) && t == tag) break;
        if (inside && !markerLine(line, '>', nullptr) && !markerLine(line, '<', nullptr)) lines.push_back(line);
    }
    size_t indent = std::string::npos;
    for (const auto& l : lines)
        if (l.find_first_not_of(' ') != std::string::npos) indent = std::min(indent, l.find_first_not_of(' '));
    std::string out;
    for (const auto& l : lines) out += (l.size() >= indent && indent != std::string::npos ? l.substr(indent) : l) + "\n";
    return out;
}

} // namespace

int main(int argc, char** argv) {
    fs::path root, outDir;
    bool check = false;
    std::vector<fs::path> docs;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--root" && i + 1 < argc) root = argv[++i];
        else if (a == "--out" && i + 1 < argc) outDir = argv[++i];
        else if (a == "--check") check = true;
        else docs.emplace_back(a);
    }
    if (root.empty() || (outDir.empty() && !check) || docs.empty()) {
        std::cerr << "usage: docsnip --root DIR (--out DIR | --check) doc.md...\n";
        return 2;
    }
    static const std::regex snippet(R"(^@snippet\s+(\S+)\s+(\S+)\s*$)");
    static const std::regex image(R"(!\[[^\]]*\]\(([^)\s]+)\))");
    int errors = 0;
    for (const fs::path& doc : docs) {
        std::ifstream in(doc);
        if (!in) {
            std::cerr << doc.string() << ": cannot open\n";
            ++errors;
            continue;
        }
        std::ostringstream rendered;
        std::string line;
        int number = 0;
        while (std::getline(in, line)) {
            ++number;
            std::smatch m;
            for (auto it = std::sregex_iterator(line.begin(), line.end(), image); it != std::sregex_iterator(); ++it) {
                const std::string target = (*it)[1];
                if (target.find("://") == std::string::npos && !fs::exists(doc.parent_path() / target)) {
                    std::cerr << doc.string() << ":" << number << ": image " << target << " does not exist\n";
                    ++errors;
                }
            }
            if (!std::regex_match(line, m, snippet)) {
                rendered << line << "\n";
                continue;
            }
            const fs::path source = root / m[1].str();
            bool found = false;
            const std::string code = fs::exists(source) ? extract(source, m[2], found) : "";
            if (!found) {
                std::cerr << doc.string() << ":" << number << ": tag '" << m[2] << "' not found in " << m[1]
                          << (fs::exists(source) ? "" : " (no such file)") << "\n";
                ++errors;
                continue;
            }
            rendered << "```" << language(source) << "\n// " << m[1] << " (" << m[2] << ")\n" << code << "```\n";
        }
        if (!check) {
            fs::create_directories(outDir);
            std::ofstream(outDir / doc.filename()) << rendered.str();
        }
    }
    return errors == 0 ? 0 : 1;
}
