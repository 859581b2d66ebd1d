"""kinoplan_tool: every cc_binary of //tools is declared through this macro.

It declares the binary and `<name>_cli_test` (tools/cli_test.sh), which runs
the binary as a user would and checks the convention of tools/cli.h and the
README's Tools table: --help (exit 0, lists its flags, including `required`
and `numeric_flag`), --helpfull, --version (exit 0, "kinoplan <version>"),
an unknown flag, a malformed number for `numeric_flag` and each `required`
flag left out (exit 2, stderr names the flag, stdout empty), and the
README's row for the binary (it exists; its --flags are exactly --help's).
//tools:tool_macro_check fails when tools/BUILD declares a cc_binary
directly, so no tool can skip this test.

Args:
  name, srcs, deps, **kwargs: those of cc_binary (deps gets //tools:cli).
  required: flags the tool refuses to run without.
  numeric_flag: one numeric flag ("" only for a tool with none: say why).
  example_args: flags that fill every required flag (defaults to
    --FLAG=x each); the malformed-number and missing-flag runs start
    from them, so they must get past parsing to the flag's own check.
"""

def kinoplan_tool(name, srcs, deps, required = [], numeric_flag = "", example_args = None, **kwargs):
    native.cc_binary(
        name = name,
        srcs = srcs,
        deps = deps + ([] if (":cli" in deps or "//tools:cli" in deps) else ["//tools:cli"]),
        **kwargs
    )
    if example_args == None:
        example_args = ["--%s=x" % f for f in required]
    native.sh_test(
        name = name + "_cli_test",
        size = "small",
        srcs = ["//tools:cli_test.sh"],
        args = [
            "$(rootpath :%s)" % name,
            "$(rootpath //:README.md)",
            name,
            ",".join(required) or "-",
            numeric_flag or "-",
        ] + example_args,
        data = [
            ":" + name,
            "//:README.md",
        ],
    )
