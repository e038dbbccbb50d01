# shellcheck shell=bash disable=SC2034 # robolanes_aot_opts is set for the scripts that source this file
# Sourced after releng/jdk.sh by the launcher and the bench scripts: the JVM's start-up cache.
# robolanes_aot_options JAR EXAMPLES sets robolanes_aot_opts to the JVM options that run JAR with a
# JDK 25 AOT cache (JEP 483/514/515: classes already loaded and linked, and method profiles, from a
# training run), making the cache first if there is none for this build of JAR and this JDK. The
# training is org.robolanes.cli.StartupTraining on the shipped examples. The cache is only an
# optimisation: on an older JDK, with ROBOLANES_AOT=off, or when anything about it fails,
# robolanes_aot_opts is empty and commands run as they would without it.
robolanes_aot_options() {
    local jar="$1" examples="$2" cache
    robolanes_aot_opts=""
    [ "${ROBOLANES_AOT:-}" != off ] && [ "${robolanes_jdk_major:-0}" -ge 25 ] || return 0
    # The JVM refuses to start when an AOT cache is combined with these; the user's choice wins.
    case "$ROBOLANES_JAVA_OPTS" in *-Xshare*|*SharedArchive*|*SharedClassListFile*|*DumpLoadedClassList*|*AOT*) return 0 ;; esac
    [ -f "$jar" ] && [ -w "$(dirname "$jar")" ] && [ -f "$JAVA_HOME/release" ] || return 0
    # One cache per JDK build, next to the jar: a JVM ignores a cache that another build made.
    cache="${jar%.jar}-$(cksum < "$JAVA_HOME/release" | cut -d' ' -f1).aot"
    robolanes_aot_settled "$cache" "$jar" || robolanes_aot_train "$cache" "$jar" "$examples"
    if robolanes_aot_made_for "$cache" "$jar"; then
        # The JVM checks the cache again (the jar's time and size, class path, JVM build, options)
        # and when it cannot use it, it says so on standard output and runs without it: that must not
        # mix with the command's output. (ROBOLANES_JAVA_OPTS=-Xlog:aot shows it: later options win.)
        robolanes_aot_opts="-XX:AOTCache=$cache -Xlog:aot*=off,cds*=off"
    fi
}

# A cache (or the mark of a failed training) carries the modification time of the jar it was made
# for, as the JVM records it: a rebuilt or copied jar has another one.
robolanes_aot_made_for() {
    [ -f "$1" ] && ! [ "$1" -nt "$2" ] && ! [ "$2" -nt "$1" ]
}

# There is a cache for this jar, or a training for it failed: not tried again before the next build.
robolanes_aot_settled() {
    robolanes_aot_made_for "$1" "$2" || robolanes_aot_made_for "$1.failed" "$2"
}

robolanes_aot_train() {
    local cache="$1" jar="$2" examples="$3" partial="$1.$$.partial"
    # One training at a time; a command that finds one running goes on without the cache.
    { exec 9>"$cache.lock"; } 2>/dev/null || return 0
    if command -v flock >/dev/null; then
        flock -n 9 || { exec 9>&-; return 0; }
        rm -f "$cache".*.partial*  # left by an interrupted training
    fi
    if ! robolanes_aot_settled "$cache" "$jar"; then  # another training may just have finished
        echo "robolanes: preparing the start-up cache (once per build)..." >&2
        # The jar's time now, in case it is rebuilt during the training.
        touch -r "$jar" "$partial.time" || { exec 9>&-; return 0; }
        # The JVM writes the cache when the training exits; the rename makes it appear whole.
        # shellcheck disable=SC2086
        if "$JAVA_HOME/bin/java" $ROBOLANES_JAVA_OPTS -XX:AOTCacheOutput="$partial" -cp "$jar" \
                org.robolanes.cli.StartupTraining "$examples" > "$cache.log" 2>&1 \
            && [ -s "$partial" ] && touch -r "$partial.time" "$partial" && mv -f "$partial" "$cache"; then
            robolanes_aot_remove_older "$jar"
        else
            echo "robolanes: could not prepare it (see $cache.log); running without it." >&2
            touch -r "$partial.time" "$cache.failed" || true
        fi
        rm -f "$partial" "$partial.config" "$partial.time"
    fi
    exec 9>&-
}

# Caches of earlier builds of the jar (for any JDK) are of no further use.
robolanes_aot_remove_older() {
    local file
    for file in "${1%.jar}"-*.aot "${1%.jar}"-*.aot.failed "${1%.jar}"-*.aot.log; do
        if [ -f "$file" ] && [ "$1" -nt "$file" ]; then rm -f "$file"; fi
    done
}
