# kinoplan: optimal kinodynamic motion planning (FMT*PFF and baselines).
#
# Packages (who may depend on whom):
#   tools/ -> planning/ -> steering/, collision/ -> dynamics/, learning/
# See README.md and docs/design.md.

exports_files(["README.md"])
