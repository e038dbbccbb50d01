package org.robolanes.analysis;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.BitSet;
import java.util.Comparator;
import java.util.HashMap;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;
import java.util.function.BiFunction;
import java.util.function.IntConsumer;

import org.robolanes.Action;
import org.robolanes.ActionDefinition;
import org.robolanes.ResourceComponent;
import org.robolanes.Sequence;
import org.robolanes.Variable;
import org.robolanes.VariableReference;
import org.robolanes.analysis.ConcurrencyReport.Cycle;
import org.robolanes.analysis.ConcurrencyReport.DataRace;
import org.robolanes.analysis.ConcurrencyReport.ForbiddenOverlap;
import org.robolanes.analysis.ConcurrencyReport.RedundantDependency;
import org.robolanes.analysis.ConcurrencyReport.UninitializedRead;
import org.robolanes.analysis.ConcurrencyReport.UnorderedOnResource;

/**
 * Finds what can go wrong when the actions of a sequence run in parallel.
 * <p>
 * <em>Happens-before</em> (hb) is the transitive closure of {@code after}. With {@code repeat}, an
 * iteration starts only when the previous one finished, so one iteration is analysed. Two actions
 * <em>may overlap</em> iff neither hb the other and their resources differ.
 * <p>
 * Reachability is computed once per sequence, never per pair by search: the components of the
 * dependency graph are taken in topological order, 64 at a time (a <em>block</em> of sources), and one
 * forward sweep over the graph sets, for every component, a 64-bit word saying which of those 64
 * reach it. The sources of the block are also gathered into 64-bit masks per lane, per definition and
 * per variable; every later action then answers each rule with a few mask operations, whatever the
 * number of pairs. Time is O((n + e) n / 64), memory O(n) besides what is found (a bit per pair of
 * actions in conflict).
 * <p>
 * Actions on a cycle never start, so nothing is said about their order or overlaps: the cycle
 * is reported, and the rest follows once it is broken.
 */
public class ConcurrencyAnalysis {

	public ConcurrencyReport analyse(Sequence sequence) {
		return new Run(sequence).report();
	}

	/** The state of one analysis; actions are indices into the dependency graph. */
	private static final class Run {

		private final DependencyGraph graph;
		private final int[] component;
		/** Per component: its action, or -1 for a cycle (whose actions are left out of every rule). */
		private final int[] actionOfComponent;

		/** Per action: the index of its lane and of its definition, or -1 if unresolved. */
		private final int[] lane;
		private final int[] definition;
		private final int laneCount;
		/** Per definition: the definitions it excludes (always of another resource). */
		private final int[][] exclusive;

		/** Per action: the lowest and highest component among its predecessors (for redundancy). */
		private final int[] firstPredecessorComponent;
		private final int[] lastPredecessorComponent;

		/** Per action: the variables it reads and where, and the one it writes (or -1). */
		private final List<Variable> variables = new ArrayList<>();
		private final Map<Variable, Integer> variableIds = new IdentityHashMap<>();
		private final int[][] reads;
		private final VariableReference[][] readSites;
		private final boolean[][] readInitialized;
		/** Per action: how many of its reads no writer is known to precede yet. */
		private final int[] uninitializedReadCount;
		private final int[] write;

		/**
		 * Per action: the actions before it in the file that may overlap it although excluded, and those on
		 * its lane with no order with it (null if none); per action and variable (see {@link #raceKey}):
		 * those before it it races with on that variable.
		 */
		private final BitSet[] overlapsBefore;
		private final BitSet[] unorderedBefore;
		private final Map<Long, BitSet> racesBefore = new HashMap<>();
		private final List<RedundantDependency> redundant = new ArrayList<>();

		Run(Sequence sequence) {
			graph = new DependencyGraph(sequence);
			int n = graph.size();
			overlapsBefore = new BitSet[n];
			unorderedBefore = new BitSet[n];
			component = new int[n];
			actionOfComponent = new int[graph.componentCount()];
			Arrays.fill(actionOfComponent, -1);
			for (int i = 0; i < n; i++) {
				component[i] = graph.componentOf(i);
				if (!graph.isOnCycle(i)) {
					actionOfComponent[component[i]] = i;
				}
			}
			Map<ResourceComponent, Integer> lanes = new IdentityHashMap<>();
			Map<ActionDefinition, Integer> definitions = new IdentityHashMap<>();
			List<ActionDefinition> definitionList = new ArrayList<>();
			lane = new int[n];
			definition = new int[n];
			write = new int[n];
			reads = new int[n][];
			readSites = new VariableReference[n][];
			readInitialized = new boolean[n][];
			uninitializedReadCount = new int[n];
			for (int i = 0; i < n; i++) {
				Action action = graph.action(i);
				ActionDefinition called = action.getDefinition();
				boolean resolved = called != null && !called.eIsProxy() && called.getResource() != null;
				lane[i] = resolved ? lanes.computeIfAbsent(called.getResource(), r -> lanes.size()) : -1;
				definition[i] = resolved ? definitions.computeIfAbsent(called, d -> {
					definitionList.add(d);
					return definitionList.size() - 1;
				}) : -1;
				Variable written = VariableAccesses.write(action);
				write[i] = written == null ? -1 : idOf(written);
				Map<Variable, VariableReference> read = VariableAccesses.reads(action);
				reads[i] = new int[read.size()];
				readSites[i] = new VariableReference[read.size()];
				readInitialized[i] = new boolean[read.size()];
				int k = 0;
				for (Map.Entry<Variable, VariableReference> entry : read.entrySet()) {
					reads[i][k] = idOf(entry.getKey());
					readSites[i][k] = entry.getValue();
					readInitialized[i][k] = entry.getKey().getInitialValue() != null;
					uninitializedReadCount[i] += readInitialized[i][k] ? 0 : 1;
					k++;
				}
			}
			laneCount = lanes.size();
			exclusive = exclusive(definitionList);
			firstPredecessorComponent = new int[n];
			lastPredecessorComponent = new int[n];
			for (int i = 0; i < n; i++) {
				firstPredecessorComponent[i] = Integer.MAX_VALUE;
				lastPredecessorComponent[i] = -1;
				for (int p : graph.predecessors(i)) {
					firstPredecessorComponent[i] = Math.min(firstPredecessorComponent[i], component[p]);
					lastPredecessorComponent[i] = Math.max(lastPredecessorComponent[i], component[p]);
				}
			}
		}

		private int idOf(Variable variable) {
			return variableIds.computeIfAbsent(variable, v -> {
				variables.add(v);
				return variables.size() - 1;
			});
		}

		private static int[][] exclusive(List<ActionDefinition> definitions) {
			List<List<Integer>> exclusive = new ArrayList<>();
			definitions.forEach(d -> exclusive.add(new ArrayList<>()));
			for (int g = 0; g < definitions.size(); g++) {
				for (int h = g + 1; h < definitions.size(); h++) {
					if (Exclusions.exclusive(definitions.get(g), definitions.get(h))) {
						exclusive.get(g).add(h);
						exclusive.get(h).add(g);
					}
				}
			}
			return exclusive.stream().map(list -> list.stream().mapToInt(Integer::intValue).toArray()).toArray(int[][]::new);
		}

		ConcurrencyReport report() {
			List<Cycle> cycles = cycles();
			sweep();
			List<UninitializedRead> uninitialized = uninitializedReads();
			Comparator<Action> byPosition = Comparator.comparingInt(graph::indexOf);
			redundant.sort(Comparator.comparing(RedundantDependency::action, byPosition)
					.thenComparingInt(r -> r.action().getAfter().indexOf(r.predecessor())));
			return new ConcurrencyReport(cycles, forbiddenOverlaps(), dataRaces(), uninitialized, unorderedOnResource(),
					List.copyOf(redundant));
		}

		/** One cycle per cyclic component: the shortest way from its first action back to itself. */
		private List<Cycle> cycles() {
			Map<Integer, Integer> firstOfComponent = new HashMap<>();
			for (int i = 0; i < graph.size(); i++) {
				if (graph.isOnCycle(i)) {
					firstOfComponent.putIfAbsent(component[i], i);
				}
			}
			return firstOfComponent.values().stream().sorted().map(start -> new Cycle(shortestCycleThrough(start))).toList();
		}

		private List<Action> shortestCycleThrough(int start) {
			if (graph.isSelfDependent(start)) {
				return List.of(graph.action(start));
			}
			Map<Integer, Integer> cameFrom = new HashMap<>();
			ArrayDeque<Integer> queue = new ArrayDeque<>(List.of(start));
			while (!queue.isEmpty()) {
				int v = queue.poll();
				for (int w : graph.successors(v)) {
					if (component[w] != component[start] || cameFrom.containsKey(w)) {
						continue;
					}
					cameFrom.put(w, v);
					if (w == start) {
						List<Action> path = new ArrayList<>();
						for (int x = cameFrom.get(start); x != start; x = cameFrom.get(x)) {
							path.add(0, graph.action(x));
						}
						path.add(0, graph.action(start));
						return path;
					}
					queue.add(w);
				}
			}
			throw new IllegalStateException("component without a cycle");
		}

		// The state of the current block. Bit i of a word stands for component blockStart + i.
		private int blockStart;
		private int blockEnd;
		/** Per component: which sources of the block reach it. */
		private long[] reach;
		/** Per lane, definition and variable: the sources of the block on it, of it, excluded by it, writing or using it. */
		private long[] laneSources;
		private long[] definitionSources;
		private long[] excludedSources;
		private long[] writerSources;
		private long[] accessorSources;

		/** The block sweeps; see the class comment. */
		private void sweep() {
			int count = graph.componentCount();
			reach = new long[count];
			laneSources = new long[laneCount];
			definitionSources = new long[exclusive.length];
			excludedSources = new long[exclusive.length];
			writerSources = new long[variables.size()];
			accessorSources = new long[variables.size()];
			for (blockStart = 0; blockStart < count; blockStart += Long.SIZE) {
				blockEnd = Math.min(blockStart + Long.SIZE, count);
				propagateReach();
				collectSources();
				for (int c = blockStart; c < count; c++) {
					int b = actionOfComponent[c];
					if (b >= 0) {
						checkAgainstBlock(b, c);
					}
				}
			}
		}

		private void propagateReach() {
			for (int c = blockStart; c < reach.length; c++) {
				long bits = c < blockEnd ? 1L << (c - blockStart) : 0L;
				for (int p : graph.componentPredecessors(c)) {
					if (p >= blockStart) {
						bits |= reach[p];
					}
				}
				reach[c] = bits;
			}
		}

		private void collectSources() {
			Arrays.fill(laneSources, 0L);
			Arrays.fill(definitionSources, 0L);
			Arrays.fill(writerSources, 0L);
			Arrays.fill(accessorSources, 0L);
			for (int c = blockStart; c < blockEnd; c++) {
				int a = actionOfComponent[c];
				if (a < 0) {
					continue;
				}
				long bit = 1L << (c - blockStart);
				if (lane[a] >= 0) {
					laneSources[lane[a]] |= bit;
					definitionSources[definition[a]] |= bit;
				}
				for (int v : reads[a]) {
					accessorSources[v] |= bit;
				}
				if (write[a] >= 0) {
					writerSources[write[a]] |= bit;
					accessorSources[write[a]] |= bit;
				}
			}
			for (int d = 0; d < exclusive.length; d++) {
				long sources = 0L;
				for (int e : exclusive[d]) {
					sources |= definitionSources[e];
				}
				excludedSources[d] = sources;
			}
		}

		/** Every rule for action b (of component c) against the sources of the block declared before it. */
		private void checkAgainstBlock(int b, int c) {
			long earlier = c < blockEnd ? (1L << (c - blockStart)) - 1 : -1L;
			long reaching = reach[c] & earlier;
			long unorderedSources = earlier & ~reach[c];
			// Far from the block every source usually reaches b, and then only redundancy can apply.
			if (unorderedSources != 0) {
				checkUnordered(b, unorderedSources);
			}
			if (uninitializedReadCount[b] > 0 && reaching != 0) {
				for (int site = 0; site < reads[b].length; site++) {
					if (!readInitialized[b][site] && (writerSources[reads[b][site]] & reaching) != 0) {
						readInitialized[b][site] = true;
						uninitializedReadCount[b]--;
					}
				}
			}
			findRedundantDependencies(b);
		}

		/** Lane order, exclusions and data races between b and sources that do not reach it. */
		private void checkUnordered(int b, long unorderedSources) {
			if (lane[b] >= 0) {
				forEachAction(laneSources[lane[b]] & unorderedSources, a -> addUnordered(a, b));
				forEachAction(excludedSources[definition[b]] & unorderedSources, a -> addOverlap(a, b));
			}
			for (int v : reads[b]) {
				if (v != write[b]) {
					int variable = v;
					forEachAction(writerSources[v] & unorderedSources, a -> addRace(variable, a, b));
				}
			}
			if (write[b] >= 0) {
				int variable = write[b];
				forEachAction(accessorSources[variable] & unorderedSources, a -> addRace(variable, a, b));
			}
		}

		/** {@code b after x} is redundant when x hb another predecessor y of b; x ranges over this block. */
		private void findRedundantDependencies(int b) {
			int[] predecessors = graph.predecessors(b);
			// Most blocks hold none of b's predecessors (they lie just before b): skip those at once.
			if (predecessors.length < 2 || lastPredecessorComponent[b] < blockStart || firstPredecessorComponent[b] >= blockEnd) {
				return;
			}
			long inBlock = 0L;
			for (int x : predecessors) {
				int cx = component[x];
				if (cx >= blockStart && cx < blockEnd && actionOfComponent[cx] == x) {
					inBlock |= 1L << (cx - blockStart);
				}
			}
			long found = 0L;
			for (int y : predecessors) {
				int cy = component[y];
				if (inBlock == 0 || cy < blockStart) {
					continue;
				}
				long self = cy < blockEnd ? 1L << (cy - blockStart) : 0L;
				long implied = inBlock & reach[cy] & ~self & ~found;
				found |= implied;
				forEachAction(implied, x -> redundant.add(new RedundantDependency(graph.action(b), graph.action(x), graph.action(y))));
			}
		}

		/** Calls the consumer with the action of each source bit that is set. */
		private void forEachAction(long bits, IntConsumer consumer) {
			while (bits != 0) {
				int bit = Long.numberOfTrailingZeros(bits);
				bits &= bits - 1;
				consumer.accept(actionOfComponent[blockStart + bit]);
			}
		}

		private void addUnordered(int a, int b) {
			addEarlier(unorderedBefore, a, b);
		}

		private void addOverlap(int a, int b) {
			addEarlier(overlapsBefore, a, b);
		}

		private void addRace(int v, int a, int b) {
			racesBefore.computeIfAbsent(raceKey(Math.max(a, b), v), key -> new BitSet()).set(Math.min(a, b));
		}

		/** Records that the earlier of a and b (in file order) conflicts with the later one. */
		private static void addEarlier(BitSet[] before, int a, int b) {
			int second = Math.max(a, b);
			if (before[second] == null) {
				before[second] = new BitSet(second);
			}
			before[second].set(Math.min(a, b));
		}

		/** Orders races by their later action, then by variable. */
		private static long raceKey(int second, int variable) {
			return (long) second << Integer.SIZE | variable;
		}

		private List<Action> actions(BitSet indices) {
			return indices.stream().mapToObj(graph::action).toList();
		}

		private List<UnorderedOnResource> unorderedOnResource() {
			return perAction(unorderedBefore, (earlier, action) -> new UnorderedOnResource(action.getLane(), earlier, action));
		}

		private List<ForbiddenOverlap> forbiddenOverlaps() {
			return perAction(overlapsBefore, ForbiddenOverlap::new);
		}

		/** One finding per action with actions before it, in file order. */
		private <T> List<T> perAction(BitSet[] before, BiFunction<List<Action>, Action, T> finding) {
			List<T> result = new ArrayList<>();
			for (int b = 0; b < before.length; b++) {
				if (before[b] != null) {
					result.add(finding.apply(actions(before[b]), graph.action(b)));
				}
			}
			return List.copyOf(result);
		}

		private List<DataRace> dataRaces() {
			return racesBefore.keySet().stream().sorted().map(key -> {
				int second = (int) (key >>> Integer.SIZE);
				int v = (int) (key & 0xffffffffL);
				return new DataRace(variables.get(v), actions(racesBefore.get(key)), graph.action(second), write[second] == v);
			}).toList();
		}

		private List<UninitializedRead> uninitializedReads() {
			List<UninitializedRead> result = new ArrayList<>();
			for (int r = 0; r < graph.size(); r++) {
				if (graph.isOnCycle(r)) {
					continue;
				}
				for (int site = 0; site < reads[r].length; site++) {
					if (!readInitialized[r][site]) {
						result.add(new UninitializedRead(graph.action(r), readSites[r][site], unorderedWriters(r, reads[r][site])));
					}
				}
			}
			return List.copyOf(result);
		}

		/** The writers of variable v that have no order with reader r: those before it in the file, then those after. */
		private List<Action> unorderedWriters(int r, int v) {
			List<Action> writers = new ArrayList<>();
			BitSet before = racesBefore.get(raceKey(r, v));
			if (before != null) {
				before.stream().filter(a -> write[a] == v).forEach(a -> writers.add(graph.action(a)));
			}
			for (int b = r + 1; b < graph.size(); b++) {
				BitSet racing = write[b] == v ? racesBefore.get(raceKey(b, v)) : null;
				if (racing != null && racing.get(r)) {
					writers.add(graph.action(b));
				}
			}
			return writers;
		}
	}
}
