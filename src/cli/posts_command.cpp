// basso posts: list the shipped post-processors, or show one resolved post
// (every key, `inherits` merged) so users can start their own from it.
#include "app.hpp"
#include "common.hpp"

#include "basso/gcode/post.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

namespace basso::cli {

namespace {

/// The shipped folder: next to the sources in a build tree, else installed.
std::filesystem::path post_dir()
{
    if (std::filesystem::is_directory(BASSO_POST_DIR))
        return BASSO_POST_DIR;
    return BASSO_INSTALLED_POST_DIR;
}

int list(const std::filesystem::path& dir)
{
    const auto posts = gcode::list_posts(dir, {dir});
    std::size_t width = 0;
    for (const auto& p : posts)
        width = std::max(width, p.name.size());
    for (const auto& p : posts)
        std::printf("%-*s  .%-6s %s\n", static_cast<int>(width), p.name.c_str(),
                    p.extension.c_str(), p.description.c_str());
    return 0;
}

} // namespace

Command add_posts_command(CLI::App& parent, const GlobalOptions&)
{
    CLI::App* app = parent.add_subcommand(
        "posts", "list the post-processors that ship (name, file extension, description)");
    auto show = std::make_shared<std::string>();
    app->add_option("--show", *show,
                    "print one post (a shipped NAME or a FILE.toml) with every key resolved");
    return {app, [show]() {
                const std::filesystem::path dir = post_dir();
                if (show->empty())
                    return list(dir);
                const gcode::Post post = naming_settings(
                    {{"post", "--show"}}, [&] { return gcode::load_post(*show, {dir}); });
                std::fputs(gcode::describe_post(post).c_str(), stdout);
                return 0;
            }};
}

} // namespace basso::cli
