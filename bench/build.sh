# Sourced by the bench scripts: builds the tool and the benchmark classes if needed and sets
# bench_classpath (the benchmarks run against the shaded tool, as users do).
bench_classes="$root/bench/target/classes"
tool_jar="$root/generator/cli/target/robolanes.jar"
if [ ! -f "$tool_jar" ] || [ ! -d "$bench_classes" ] \
    || [ -n "$(find "$root/bench/src" "$root/analysis/src" "$root/dsl-xtext" "$root/generator" -name '*.java' -newer "$tool_jar" -print -quit 2>/dev/null)" ]; then
    echo "bench: building (first use takes a few minutes)..." >&2
    (cd "$root" && ./mvnw -B -q package -DskipTests -pl bench -am) >&2
fi
bench_classpath="$bench_classes:$tool_jar"
