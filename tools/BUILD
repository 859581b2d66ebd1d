# tools/: the command lines. The only package that reads flags or prints for
# people. Each tool owns one section below; keep edits inside your section.
package(default_visibility = ["//visibility:public"])

exports_files(["dev.sh"])
