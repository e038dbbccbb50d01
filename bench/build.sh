# shellcheck shell=bash disable=SC2034,SC2154 # uses root and sets bench_classpath for the bench script that sources it
# Sourced by the bench scripts: builds the tool and the benchmark classes if needed and sets
# bench_classpath (the benchmarks run against the shaded tool, as users do) and robolanes_aot_opts
# (the launcher's start-up cache, releng/aot.sh). The tool's jar comes first: a JVM uses an AOT
# cache only with the class path it was made with, or that path with entries added after it.
tool_jar="$root/cli/target/robolanes.jar"
bench_jar="$root/bench/target/robolanes-bench.jar"
if [ ! -f "$tool_jar" ] || [ ! -f "$bench_jar" ] \
    || [ -n "$(find "$root/bench/src" "$root/analysis/src" "$root/edit/src" "$root/dsl-xtext" "$root/generator" "$root/cli" -name '*.java' -newer "$tool_jar" -print -quit 2>/dev/null)" ]; then
    echo "bench: building (first use takes a few minutes)..." >&2
    (cd "$root" && ./mvnw -B -q package -DskipTests -pl bench -am) >&2
fi
bench_classpath="$tool_jar:$bench_jar"
. "$root/releng/aot.sh"
robolanes_aot_options "$tool_jar" "$root/examples"
