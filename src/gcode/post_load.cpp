// Reading post files: find the file, parse it, check it, merge its `inherits`
// chain (child keys win, tables merge key by key) and fill a Post.
#include "post_apply.hpp"
#include "post_schema.hpp"

#include "basso/core/error.hpp"
#include "basso/gcode/post.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <fstream>
#include <sstream>

namespace basso::gcode {

namespace fs = std::filesystem;

namespace {

bool looks_like_path(const std::string& text)
{
    return text.find('/') != std::string::npos ||
           (text.size() > 5 && text.compare(text.size() - 5, 5, ".toml") == 0);
}

std::string shipped_names(const std::vector<fs::path>& dirs)
{
    std::vector<std::string> names;
    for (const fs::path& dir : dirs) {
        std::error_code ec;
        for (const auto& entry : fs::directory_iterator(dir, ec))
            if (entry.path().extension() == ".toml")
                names.push_back(entry.path().stem().string());
    }
    std::sort(names.begin(), names.end());
    names.erase(std::unique(names.begin(), names.end()), names.end());
    std::string out;
    for (const std::string& n : names)
        out += (out.empty() ? "" : ", ") + n;
    return out.empty() ? "none found" : out;
}

/// NAME in `dirs` (NAME.toml), or an empty path.
fs::path find_named(const std::string& name, const std::vector<fs::path>& dirs)
{
    for (const fs::path& dir : dirs) {
        const fs::path candidate = dir / (name + ".toml");
        if (fs::is_regular_file(candidate))
            return candidate;
    }
    return {};
}

std::string read_text(const fs::path& path, const std::string& source, const std::string& key)
{
    std::ifstream in(path, std::ios::binary);
    if (!in || fs::is_directory(path))
        throw InputError(source, key, "cannot read post file " + path.string());
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

toml::table parse_checked(const std::string& text, const fs::path& source)
{
    toml::table table;
    try {
        table = toml::parse(text, source.string());
    } catch (const toml::parse_error& e) {
        throw InputError(source.string(), "line " + std::to_string(e.source().begin.line),
                         std::string(e.description()));
    }
    detail::validate_post_table(table, source.string());
    return table;
}

/// Where `inherits = parent` of `file` points.
fs::path resolve_parent(const std::string& parent, const fs::path& file,
                        const std::vector<fs::path>& dirs)
{
    const fs::path folder = file.parent_path();
    if (looks_like_path(parent))
        return fs::path(parent).is_absolute() ? fs::path(parent) : folder / parent;
    std::vector<fs::path> search = {folder.empty() ? fs::path(".") : folder};
    search.insert(search.end(), dirs.begin(), dirs.end());
    fs::path found = find_named(parent, search);
    if (found.empty())
        throw InputError(file.string(), "inherits",
                         "no post named '" + parent + "' (known: " + shipped_names(search) + ")");
    return found;
}

void overlay(toml::table& base, const toml::table& top)
{
    for (const auto& [key, node] : top) {
        toml::node* existing = base.get(key);
        if (existing && existing->is_table() && node.is_table())
            overlay(*existing->as_table(), *node.as_table());
        else
            base.insert_or_assign(key, node);
    }
}

struct Chain {
    toml::table merged;
    std::vector<std::string> parents;
    std::vector<std::string> visited; ///< canonical paths, for cycles
};

void load_chain(const toml::table& own, const fs::path& file, const std::vector<fs::path>& dirs,
                Chain& chain)
{
    std::error_code ec;
    const fs::path canonical = fs::weakly_canonical(file, ec);
    const std::string id = ec ? file.string() : canonical.string();
    if (std::find(chain.visited.begin(), chain.visited.end(), id) != chain.visited.end()) {
        std::string cycle;
        for (const std::string& v : chain.visited)
            cycle += fs::path(v).filename().string() + " -> ";
        throw InputError(file.string(), "inherits",
                         "cyclic inherits: " + cycle + fs::path(id).filename().string());
    }
    chain.visited.push_back(id);
    toml::table mine = own;
    if (const auto parent = own["inherits"].value<std::string>()) {
        const fs::path parent_file = resolve_parent(*parent, file, dirs);
        const toml::table parent_table =
            parse_checked(read_text(parent_file, file.string(), "inherits"), parent_file);
        chain.parents.push_back(*parent);
        load_chain(parent_table, parent_file, dirs, chain);
    }
    mine.erase("inherits");
    overlay(chain.merged, mine);
}

} // namespace

Post parse_post(const std::string& toml_text, const fs::path& source,
                const std::vector<fs::path>& search_dirs)
{
    const toml::table own = parse_checked(toml_text, source);
    Chain chain;
    load_chain(own, source, search_dirs, chain);
    Post post;
    post.source = source;
    post.inherits = chain.parents;
    post.name = source.stem().string();
    detail::apply_post_table(chain.merged, post, source.string());
    return post;
}

Post load_post(const std::string& name_or_path, const std::vector<fs::path>& search_dirs)
{
    fs::path file;
    if (looks_like_path(name_or_path)) {
        file = name_or_path;
        if (!fs::is_regular_file(file))
            throw InputError(name_or_path, "no such post file");
    } else {
        file = find_named(name_or_path, search_dirs);
        if (file.empty())
            throw InputError("post", "no post named '" + name_or_path +
                                         "' (known: " + shipped_names(search_dirs) + ")");
    }
    return parse_post(read_text(file, file.string(), ""), file, search_dirs);
}

std::vector<PostSummary> list_posts(const fs::path& dir, const std::vector<fs::path>& search_dirs)
{
    std::vector<fs::path> files;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(dir, ec))
        if (entry.is_regular_file() && entry.path().extension() == ".toml")
            files.push_back(entry.path());
    if (ec)
        throw InputError(dir.string(), "cannot list post-processors: " + ec.message());
    std::sort(files.begin(), files.end());
    std::vector<PostSummary> result;
    for (const fs::path& file : files) {
        const Post post = load_post(file.string(), search_dirs);
        result.push_back({post.name, post.extension, post.description, file});
    }
    return result;
}

} // namespace basso::gcode
