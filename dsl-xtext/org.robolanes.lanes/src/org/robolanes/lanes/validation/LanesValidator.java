package org.robolanes.lanes.validation;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.stream.Collectors;

import org.eclipse.emf.common.util.URI;
import org.eclipse.emf.ecore.EObject;
import org.eclipse.xtext.EcoreUtil2;
import org.eclipse.xtext.validation.Check;
import org.eclipse.xtext.validation.ComposedChecks;
import org.robolanes.robotclass.validation.DurationValidator;
import org.robolanes.Action;
import org.robolanes.ActionDefinition;
import org.robolanes.Argument;
import org.robolanes.FieldValue;
import org.robolanes.Import;
import org.robolanes.NamedElement;
import org.robolanes.Parameter;
import org.robolanes.Repeat;
import org.robolanes.RobolanesPackage.Literals;
import org.robolanes.Sequence;
import org.robolanes.StructLiteral;
import org.robolanes.StructType;
import org.robolanes.Variable;
import org.robolanes.VariableReference;
import org.robolanes.analysis.ConcurrencyAnalysis;
import org.robolanes.analysis.ConcurrencyReport;
import org.robolanes.analysis.ConcurrencyReport.Cycle;
import org.robolanes.analysis.ConcurrencyReport.DataRace;
import org.robolanes.analysis.ConcurrencyReport.ForbiddenOverlap;
import org.robolanes.analysis.ConcurrencyReport.RedundantDependency;
import org.robolanes.analysis.ConcurrencyReport.UninitializedRead;
import org.robolanes.analysis.ConcurrencyReport.UnorderedOnResource;
import org.robolanes.analysis.Exclusions;
import org.robolanes.analysis.IssueCodes;
import org.robolanes.edit.Labels;
import org.robolanes.analysis.Types;
import org.robolanes.analysis.VariableAccesses;
import org.robolanes.lanes.scoping.ImportedFiles;
import org.robolanes.robotclass.validation.UniqueNames;

import com.google.inject.Inject;

/**
 * The rules of sequences. Each message names the actions involved and, where one exists, the
 * {@code after} that fixes it; the issue data of those diagnostics is {@code [action, predecessor]}:
 * "add {@code after predecessor} to {@code action}".
 */
@ComposedChecks(validators = DurationValidator.class)
public class LanesValidator extends AbstractLanesValidator {

	/** How many other actions a diagnostic names before it only counts the rest. */
	private static final int NAMES_LISTED = 3;

	@Inject
	private ConcurrencyAnalysis concurrencyAnalysis;

	/** Variables and actions share one namespace: both become names in generated code. */
	@Check
	public void checkNamesAreUnique(Sequence sequence) {
		List<NamedElement> names = new ArrayList<>(sequence.getVariables());
		names.addAll(sequence.getActions());
		for (UniqueNames.Duplicate duplicate : UniqueNames.duplicates(names)) {
			error(duplicate.message("sequence " + sequence.getName()), duplicate.element(), Literals.NAMED_ELEMENT__NAME,
					IssueCodes.DUPLICATE_NAME);
		}
	}

	@Check
	public void checkEveryParameterIsBoundOnce(Action action) {
		ActionDefinition definition = resolved(action.getDefinition());
		if (definition == null) {
			return;
		}
		Set<Parameter> bound = new HashSet<>();
		for (Argument argument : action.getArguments()) {
			Parameter parameter = resolved(argument.getParameter());
			if (parameter != null && !bound.add(parameter)) {
				error("Parameter '" + parameter.getName() + "' is bound twice; bind it once.", argument,
						Literals.ARGUMENT__PARAMETER, IssueCodes.UNBOUND_PARAMETER);
			}
		}
		for (Parameter parameter : definition.getParameters()) {
			if (!bound.contains(parameter)) {
				error("'" + action.getName() + "' does not bind parameter '" + parameter.getName() + "' of " + signature(definition)
						+ ". Add " + parameter.getName() + " = <" + Types.nameOf(parameter.getType()) + " value>.", action,
						Literals.ACTION__DEFINITION, IssueCodes.UNBOUND_PARAMETER, parameter.getName());
			}
		}
	}

	@Check
	public void checkArgumentType(Argument argument) {
		Parameter parameter = resolved(argument.getParameter());
		if (parameter != null && argument.getValue() != null && !Types.fits(parameter.getType(), argument.getValue())) {
			error("Parameter '" + parameter.getName() + "' expects " + Types.nameOf(parameter.getType()) + ", but gets "
					+ Types.describe(argument.getValue()) + ".", argument, Literals.ARGUMENT__VALUE, IssueCodes.TYPE_MISMATCH);
		}
	}

	@Check
	public void checkResultBinding(Action action) {
		ActionDefinition definition = resolved(action.getDefinition());
		Variable result = resolved(action.getResult());
		if (definition == null || result == null) {
			return;
		}
		String call = definition.getResource().getName() + "." + definition.getName();
		if (definition.getReturnType() == null) {
			error(call + " returns nothing, so there is no result to store in '" + result.getName() + "'. Remove '-> "
					+ result.getName() + "'.", action, Literals.ACTION__RESULT, IssueCodes.NO_RESULT);
		} else if (!Types.isAssignable(resolved(result.getType()), resolved(definition.getReturnType()))) {
			error(call + " returns " + Types.nameOf(definition.getReturnType()) + ", which cannot be stored in '" + result.getName()
					+ "' of type " + Types.nameOf(result.getType()) + ".", action, Literals.ACTION__RESULT, IssueCodes.TYPE_MISMATCH);
		}
	}

	@Check
	public void checkInitialValue(Variable variable) {
		if (variable.getInitialValue() == null) {
			return;
		}
		List<VariableReference> references = VariableAccesses.references(variable.getInitialValue());
		if (!references.isEmpty()) {
			error("The initial value of '" + variable.getName() + "' names variable '" + references.get(0).getVariable().getName()
					+ "'; initial values are constants, set before any action runs.", variable, Literals.VARIABLE__INITIAL_VALUE,
					IssueCodes.NON_CONSTANT_INITIAL_VALUE);
		} else if (!Types.fits(resolved(variable.getType()), variable.getInitialValue())) {
			error("'" + variable.getName() + "' is of type " + Types.nameOf(variable.getType()) + ", but its initial value is a "
					+ Types.describe(variable.getInitialValue()) + ".", variable, Literals.VARIABLE__INITIAL_VALUE,
					IssueCodes.TYPE_MISMATCH);
		}
	}

	@Check
	public void checkStructLiteralSetsEveryFieldOnce(StructLiteral literal) {
		StructType struct = Types.structOf(literal);
		if (struct == null) {
			return;
		}
		Set<Object> set = new HashSet<>();
		for (FieldValue value : literal.getFieldValues()) {
			if (value.getField() != null && !value.getField().eIsProxy() && !set.add(value.getField())) {
				error("Field '" + value.getField().getName() + "' is set twice.", value, Literals.FIELD_VALUE__FIELD,
						IssueCodes.DUPLICATE_NAME);
			}
		}
		List<String> missing = struct.getFields().stream().filter(field -> !set.contains(field)).map(field -> field.getName()).toList();
		if (!missing.isEmpty()) {
			error("This " + struct.getName() + " value does not set " + (missing.size() == 1 ? "field " : "fields ")
					+ missing.stream().map(name -> "'" + name + "'").collect(Collectors.joining(", "))
					+ "; a struct value sets every field.", literal, null, IssueCodes.TYPE_MISMATCH);
		}
	}

	@Check
	public void checkFieldValueType(FieldValue value) {
		if (value.getField() != null && !value.getField().eIsProxy() && value.getValue() != null
				&& !Types.fits(resolved(value.getField().getType()), value.getValue())) {
			error("Field '" + value.getField().getName() + "' is of type " + Types.nameOf(value.getField().getType()) + ", but gets "
					+ Types.describe(value.getValue()) + ".", value, Literals.FIELD_VALUE__VALUE, IssueCodes.TYPE_MISMATCH);
		}
	}

	@Check
	public void checkRepeatCount(Repeat repeat) {
		if (repeat.isSetCount() && repeat.getCount() < 1) {
			error("A sequence repeats at least once: write 'repeat 1 times' or more, or 'repeat' to run forever.", repeat,
					Literals.REPEAT__COUNT, IssueCodes.INVALID_REPEAT);
		}
	}

	@Check
	public void checkImportResolves(Import anImport) {
		String path = anImport.getImportURI();
		if (path == null || path.isEmpty()) {
			return;
		}
		URI base = anImport.eResource().getURI();
		String refusal = ImportedFiles.refusal(base, path);
		if (refusal != null) {
			error(refusal, anImport, Literals.IMPORT__IMPORT_URI, IssueCodes.UNKNOWN_REFERENCE);
			return;
		}
		URI resolved = ImportedFiles.resolve(base, path);
		if (!EcoreUtil2.isValidUri(anImport, resolved)) {
			error("Cannot find '" + path + "'" + (resolved.isFile() ? " (looked for " + resolved.toFileString() + ")" : "")
					+ ". Import paths are relative to this file.", anImport, Literals.IMPORT__IMPORT_URI, IssueCodes.UNKNOWN_REFERENCE);
		}
	}

	@Check
	public void checkNoCycle(Sequence sequence) {
		for (Cycle cycle : report(sequence).cycles()) {
			List<Action> actions = cycle.actions();
			Action first = actions.get(0);
			Action last = actions.get(actions.size() - 1);
			String path = actions.stream().map(Action::getName).collect(Collectors.joining(" -> ")) + " -> " + first.getName();
			error("Dependency cycle: " + path + ". These actions wait for each other and can never start; remove one of these 'after' dependencies.",
					first, Literals.ACTION__AFTER, first.getAfter().indexOf(last), IssueCodes.CYCLE,
					actions.stream().map(Action::getName).toArray(String[]::new));
		}
	}

	@Check
	public void checkNoForbiddenOverlap(Sequence sequence) {
		for (ForbiddenOverlap overlap : report(sequence).forbiddenOverlaps()) {
			Exclusions.Declaration declaration = overlap.declaration();
			Action action = overlap.second();
			error("'" + action.getName() + "' (" + callOf(action) + ") and '" + overlap.first().getName() + "' (" + callOf(overlap.first())
					+ ") may run at the same time, but " + declaration.declaring().getName() + " is declared not simultaneous with "
					+ Exclusions.nameOf(declaration.target()) + ". " + fix(action, overlap.first())
					+ more(overlap.earlier(), " '" + action.getName() + "' may run at the same time as ", ", which is forbidden too."),
					action, Literals.NAMED_ELEMENT__NAME, IssueCodes.FORBIDDEN_OVERLAP, action.getName(), overlap.first().getName());
		}
	}

	@Check
	public void checkVariablesAreWrittenBeforeRead(Sequence sequence) {
		for (UninitializedRead read : report(sequence).uninitializedReads()) {
			Variable variable = read.variable();
			String reader = read.reader().getName();
			String message;
			String[] data;
			if (read.unorderedWriters().isEmpty()) {
				message = "'" + reader + "' reads '" + variable.getName() + "', which has no initial value, and no action writes it before '"
						+ reader + "'. Give it one (var " + variable.getName() + ": " + Types.nameOf(variable.getType())
						+ " = ...) or first run an action that stores its result in it.";
				data = new String[0];
			} else {
				String writer = read.unorderedWriters().get(0).getName();
				message = "'" + reader + "' reads '" + variable.getName() + "', which has no initial value, and no action writes it before '"
						+ reader + "'. Add 'after " + writer + "' to '" + reader + "', or give '" + variable.getName() + "' an initial value.";
				data = new String[] { reader, writer };
			}
			error(message, read.at(), Literals.VARIABLE_REFERENCE__VARIABLE, IssueCodes.UNINITIALIZED_VARIABLE, data);
		}
	}

	@Check
	public void checkNoDataRace(Sequence sequence) {
		for (DataRace race : report(sequence).dataRaces()) {
			String what = race.firstWrites() && race.secondWrites()
					? "'" + race.first().getName() + "' and '" + race.second().getName() + "' both write it"
					: "'" + (race.firstWrites() ? race.first() : race.second()).getName() + "' writes it while '"
							+ (race.firstWrites() ? race.second() : race.first()).getName() + "' reads it";
			String message = "Data race on '" + race.variable().getName() + "': " + what
					+ ", and neither comes after the other, so the value used is undetermined. " + fix(race.second(), race.first())
					+ more(race.earlier(), " '" + race.second().getName() + "' races on '" + race.variable().getName() + "' with ", " too.");
			String[] data = { race.second().getName(), race.first().getName() };
			if (race.secondWrites()) {
				error(message, race.second(), Literals.ACTION__RESULT, IssueCodes.DATA_RACE, data);
			} else {
				error(message, VariableAccesses.reads(race.second()).get(race.variable()), Literals.VARIABLE_REFERENCE__VARIABLE,
						IssueCodes.DATA_RACE, data);
			}
		}
	}

	/** The nearest one's fix, applied at every warning, chains the resource's actions in file order. */
	@Check
	public void checkActionsOnOneResourceAreOrdered(Sequence sequence) {
		for (UnorderedOnResource rivals : report(sequence).unorderedOnResource()) {
			Action action = rivals.second();
			String resource = rivals.resource().getName();
			warning("'" + rivals.first().getName() + "' and '" + action.getName() + "' both run on " + resource
					+ " and neither comes after the other, so their order is undetermined. " + fix(action, rivals.first())
					+ more(rivals.earlier(), " '" + action.getName() + "' has no order with ", " on " + resource + " either."),
					action, Literals.NAMED_ELEMENT__NAME, IssueCodes.UNORDERED_ON_RESOURCE, action.getName(), rivals.first().getName());
		}
	}

	@Check
	public void checkNoRedundantDependency(Sequence sequence) {
		for (RedundantDependency redundant : report(sequence).redundantDependencies()) {
			Action action = redundant.action();
			info("'after " + redundant.predecessor().getName() + "' is redundant: '" + action.getName() + "' already comes after '"
					+ redundant.predecessor().getName() + "' through '" + redundant.through().getName() + "'.", action,
					Literals.ACTION__AFTER, action.getAfter().indexOf(redundant.predecessor()), IssueCodes.REDUNDANT_DEPENDENCY,
					action.getName(), redundant.predecessor().getName());
		}
	}

	@Check
	public void checkNoRepeatedDependency(Action action) {
		Set<Action> listed = new HashSet<>();
		for (int i = 0; i < action.getAfter().size(); i++) {
			Action predecessor = action.getAfter().get(i);
			if (!predecessor.eIsProxy() && !listed.add(predecessor)) {
				info("'after " + predecessor.getName() + "' is redundant: '" + predecessor.getName() + "' is listed twice.", action,
						Literals.ACTION__AFTER, i, IssueCodes.REDUNDANT_DEPENDENCY, action.getName(), predecessor.getName());
			}
		}
	}

	/** The concurrency analysis of a sequence, computed once per validation run and shared by the checks above. */
	private ConcurrencyReport report(Sequence sequence) {
		Map<Object, Object> context = getContext();
		if (context == null) {
			return concurrencyAnalysis.analyse(sequence);
		}
		return (ConcurrencyReport) context.computeIfAbsent(List.of(ConcurrencyReport.class, sequence),
				key -> concurrencyAnalysis.analyse(sequence));
	}

	/**
	 * The checks about pairs of actions report once per action, at the later of each pair, naming the
	 * nearest action before it (see {@link ConcurrencyReport}); this is their sentence about the other
	 * earlier actions, or nothing if there are none.
	 */
	private static String more(List<Action> earlier, String before, String after) {
		return earlier.size() < 2 ? "" : before + names(earlier.subList(0, earlier.size() - 1)) + after;
	}

	/** 'a', 'b' and 'c'; beyond three names, 'a', 'b', 'c' and N more. */
	private static String names(List<Action> actions) {
		List<String> quoted = actions.stream().limit(NAMES_LISTED).map(a -> "'" + a.getName() + "'").toList();
		if (actions.size() > NAMES_LISTED) {
			return String.join(", ", quoted) + " and " + (actions.size() - NAMES_LISTED) + " more";
		}
		return quoted.size() == 1 ? quoted.get(0)
				: String.join(", ", quoted.subList(0, quoted.size() - 1)) + " and " + quoted.get(quoted.size() - 1);
	}

	private static String fix(Action action, Action predecessor) {
		return "Add 'after " + predecessor.getName() + "' to '" + action.getName() + "'.";
	}

	private static String callOf(Action action) {
		ActionDefinition definition = action.getDefinition();
		return definition.getResource().getName() + "." + definition.getName();
	}

	private static String signature(ActionDefinition definition) {
		return definition.getResource().getName() + "." + definition.getName() + "("
				+ definition.getParameters().stream().map(Labels::parameter).collect(Collectors.joining(", "))
				+ ")";
	}

	private static <T extends EObject> T resolved(T object) {
		return object == null || object.eIsProxy() ? null : object;
	}
}
