package org.robolanes.design.vsm;

import java.lang.reflect.Method;
import java.lang.reflect.Modifier;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.function.Predicate;

import org.eclipse.emf.ecore.EClass;
import org.eclipse.emf.ecore.EClassifier;
import org.eclipse.emf.ecore.EPackage;
import org.eclipse.emf.ecore.EReference;
import org.eclipse.emf.ecore.EStructuralFeature;
import org.w3c.dom.Attr;
import org.w3c.dom.Document;
import org.w3c.dom.Element;
import org.w3c.dom.NamedNodeMap;

/**
 * Checks a Sirius viewpoint specification against what it names outside Sirius, which Sirius itself
 * only finds out when someone opens a diagram:
 * <ul>
 * <li>type names ({@code domainClass}, {@code typeName}, AQL type literals) name classes of the meta-model;</li>
 * <li>feature names ({@code SetValue}/{@code Unset.featureName}, {@code CreateInstance.referenceName}
 * and the navigations in AQL expressions) exist in the meta-model, on the class itself where the
 * context is known (inside a {@code CreateInstance});</li>
 * <li>references to elements of the file itself resolve, to an element of the right kind;</li>
 * <li>services called from AQL are public methods of the Java extensions, with the receiver as first parameter.</li>
 * </ul>
 * Expressions are read as text: a navigation is {@code .name} not followed by {@code (}, a call is
 * {@code .name(} or {@code ->name(}. Sirius's own model is not at hand, so its navigations are allowed
 * by name ({@link #SIRIUS_NAVIGATIONS}), as are AQL's standard services ({@link #AQL_SERVICES}).
 */
public final class VsmChecker {

	/** What was found, and how much was looked at (so that a test can tell a check that saw nothing). */
	public record Result(List<String> problems, int expressions, int references, int serviceCalls) {
	}

	/**
	 * Sirius variables and the Sirius features an expression may navigate from them: {@code target} of
	 * every view ({@code DSemanticDecorator.target}: the diagram and the views of a tool's context), and
	 * the ends of an edge ({@code DEdge.sourceNode}, {@code targetNode}).
	 */
	static final Map<String, Set<String>> SIRIUS_NAVIGATIONS = Map.of(
			"diagram", Set.of("target"),
			"containerView", Set.of("target"),
			"elementView", Set.of("target", "sourceNode", "targetNode"),
			"sourceView", Set.of("target"),
			"targetView", Set.of("target"),
			"view", Set.of("target"),
			"sourceNode", Set.of("target"),
			"targetNode", Set.of("target"));

	/** AQL's standard services (EObject, collection, string, number and type services): never Java extensions. */
	static final Set<String> AQL_SERVICES = Set.of(
			"eContainer", "eContainerOrSelf", "eContents", "eAllContents", "eClass", "eInverse", "eGet", "eCrossReferences",
			"eResource", "ancestors", "siblings", "precedingSiblings", "followingSiblings",
			"oclAsType", "oclIsKindOf", "oclIsTypeOf", "toString", "trace",
			"select", "reject", "collect", "any", "exists", "forAll", "one", "isUnique", "closure", "sortedBy", "filter",
			"size", "isEmpty", "notEmpty", "includes", "excludes", "includesAll", "excludesAll", "including", "excluding",
			"first", "last", "at", "indexOf", "reverse", "asSequence", "asSet", "asOrderedSet", "union", "intersection",
			"sum", "count", "max", "min", "subOrderedSet", "subSequence", "append", "prepend", "insertAt",
			"concat", "substring", "toUpper", "toLower", "toUpperFirst", "toLowerFirst", "startsWith", "endsWith", "contains",
			"matches", "replace", "replaceAll", "trim", "tokenize", "index", "lastIndex", "equalsIgnoreCase", "prefix",
			"toInteger", "toReal", "abs", "floor", "round", "div", "mod");

	private static final Set<String> NODE_MAPPINGS = Set.of("nodeMappings", "subNodeMappings", "borderedNodeMappings");
	private static final Set<String> CONTAINER_MAPPINGS = Set.of("containerMappings", "subContainerMappings");

	private static final ReferenceKind MAPPING = ReferenceKind.element("a mapping", Set.of("nodeMappings", "subNodeMappings",
			"borderedNodeMappings", "containerMappings", "subContainerMappings", "edgeMappings"));
	private static final ReferenceKind NODE_MAPPING = ReferenceKind.element("a node mapping", NODE_MAPPINGS);
	private static final ReferenceKind CONTAINER_MAPPING = ReferenceKind.element("a container mapping", CONTAINER_MAPPINGS);

	/** What each reference attribute must point at; other {@code //@...} values must at least resolve. */
	private static final Map<String, ReferenceKind> REFERENCE_KINDS = Map.ofEntries(
			Map.entry("sourceMapping", MAPPING),
			Map.entry("targetMapping", MAPPING),
			Map.entry("mapping", MAPPING),
			Map.entry("mappings", MAPPING),
			Map.entry("reusedMappings", MAPPING),
			Map.entry("extraMappings", MAPPING),
			Map.entry("extraSourceMappings", MAPPING),
			Map.entry("extraTargetMappings", MAPPING),
			Map.entry("nodeMappings", NODE_MAPPING),
			Map.entry("reusedNodeMappings", NODE_MAPPING),
			Map.entry("reusedBorderedNodeMappings", NODE_MAPPING),
			Map.entry("containerMappings", CONTAINER_MAPPING),
			Map.entry("reusedContainerMappings", CONTAINER_MAPPING),
			Map.entry("edgeMappings", ReferenceKind.element("an edge mapping", Set.of("edgeMappings"))),
			Map.entry("deletionDescription", ReferenceKind.tool("DeleteElementDescription")),
			Map.entry("labelDirectEdit", ReferenceKind.tool("DirectEditLabel")),
			Map.entry("doubleClickDescription", ReferenceKind.tool("DoubleClickDescription")),
			Map.entry("reconnections", ReferenceKind.tool("ReconnectEdgeDescription")),
			Map.entry("dropDescriptions", ReferenceKind.tool("ContainerDropDescription")));

	/** Reference attributes an element of this kind cannot do without. */
	private static final Map<String, List<String>> REQUIRED_REFERENCES = Map.of(
			"edgeMappings", List.of("sourceMapping", "targetMapping"),
			"NodeCreationDescription", List.of("nodeMappings"),
			"ContainerCreationDescription", List.of("containerMappings"),
			"EdgeCreationDescription", List.of("edgeMappings"));

	/** Model operations that run their sub-operations in their own context. */
	private static final Set<String> CONTEXT_PRESERVING = Set.of("SetValue", "Unset", "If", "Let");

	/** What the feature interpreter ({@code feature:}) offers besides the meta-model's features. */
	private static final Set<String> FEATURE_INTERPRETER_EXTRAS = Set.of("eContents", "eAllContents", "eContainer", "eClass", "eCrossReferences");

	private record ReferenceKind(String description, Predicate<Element> accepts) {
		static ReferenceKind element(String description, Set<String> elementNames) {
			return new ReferenceKind(description, element -> elementNames.contains(element.getLocalName()));
		}

		static ReferenceKind tool(String type) {
			return new ReferenceKind("a " + type, element -> VsmXml.type(element).equals(type));
		}
	}

	private final EPackage metamodel;
	private final ClassLoader classLoader;

	/** Checks against this meta-model; Java extensions are loaded through the given class loader. */
	public VsmChecker(EPackage metamodel, ClassLoader classLoader) {
		this.metamodel = metamodel;
		this.classLoader = classLoader;
	}

	public Result check(Document vsm) {
		return new Run(vsm).result();
	}

	/** One check of one document: collects problems and counts. */
	private final class Run {

		private final Document vsm;
		private final List<String> problems = new ArrayList<>();
		private final List<Method> services = new ArrayList<>();
		private int expressions;
		private int references;
		private int serviceCalls;

		Run(Document vsm) {
			this.vsm = vsm;
		}

		Result result() {
			List<Element> elements = VsmXml.elements(vsm);
			elements.stream().filter(e -> e.getLocalName().equals("ownedJavaExtensions")).forEach(this::loadServices);
			for (Element element : elements) {
				checkMetamodelReference(element);
				checkClassName(element, "domainClass");
				checkClassName(element, "typeName");
				checkOperationFeatures(element);
				checkRequiredReferences(element);
				NamedNodeMap attributes = element.getAttributes();
				for (int i = 0; i < attributes.getLength(); i++) {
					Attr attribute = (Attr) attributes.item(i);
					checkExpression(element, attribute.getLocalName(), attribute.getValue());
					checkReferences(element, attribute.getLocalName(), attribute.getValue());
				}
			}
			return new Result(List.copyOf(problems), expressions, references, serviceCalls);
		}

		private void problem(Element element, String attribute, String value, String what) {
			problems.add(VsmXml.describe(element) + ", " + attribute + " \"" + value + "\": " + what);
		}

		private void loadServices(Element extension) {
			String name = extension.getAttribute("qualifiedClassName");
			try {
				Class<?> type = Class.forName(name, false, classLoader);
				type.getConstructor();
				Arrays.stream(type.getMethods()).filter(m -> m.getDeclaringClass() != Object.class).forEach(services::add);
			} catch (ClassNotFoundException | NoSuchMethodException e) {
				problem(extension, "qualifiedClassName", name, "no class of that name with a public no-argument constructor");
			}
		}

		private void checkMetamodelReference(Element element) {
			if (element.getLocalName().equals("metamodel") && !element.getAttribute("href").equals(metamodel.getNsURI() + "#/")) {
				problem(element, "href", element.getAttribute("href"), "the meta-model is " + metamodel.getNsURI() + "#/");
			}
		}

		private void checkClassName(Element element, String attribute) {
			String value = element.getAttribute(attribute);
			if (!value.isEmpty() && eClass(value) == null) {
				problem(element, attribute, value, "names no class of " + metamodel.getName() + " (write " + metamodel.getName() + "::Class)");
			}
		}

		private EClass eClass(String qualifiedName) {
			String prefix = metamodel.getName() + "::";
			return qualifiedName.startsWith(prefix) && metamodel.getEClassifier(qualifiedName.substring(prefix.length())) instanceof EClass c ? c : null;
		}

		private void checkOperationFeatures(Element element) {
			String type = VsmXml.type(element);
			if (type.equals("SetValue") || type.equals("Unset")) {
				checkFeature(element, "featureName", contextOf((Element) element.getParentNode()),
						feature -> feature.isChangeable(), "a changeable feature");
			} else if (type.equals("CreateInstance")) {
				EClass created = eClass(element.getAttribute("typeName"));
				checkFeature(element, "referenceName", contextOf((Element) element.getParentNode()),
						feature -> feature instanceof EReference reference && reference.isContainment()
								&& (created == null || reference.getEReferenceType().isSuperTypeOf(created)),
						"a containment reference" + (created == null ? "" : " that holds " + created.getName()));
			}
		}

		/** The class of the object operations inside this element run on, where it is known: that of a CreateInstance. */
		private EClass contextOf(Element operation) {
			String type = VsmXml.type(operation);
			if (type.equals("CreateInstance")) {
				return eClass(operation.getAttribute("typeName"));
			}
			return CONTEXT_PRESERVING.contains(type) && operation.getParentNode() instanceof Element parent ? contextOf(parent) : null;
		}

		private void checkFeature(Element element, String attribute, EClass context, Predicate<EStructuralFeature> fits, String wanted) {
			String name = element.getAttribute(attribute);
			if (context != null) {
				EStructuralFeature feature = context.getEStructuralFeature(name);
				if (feature == null || !fits.test(feature)) {
					problem(element, attribute, name, "is not " + wanted + " of " + context.getName());
				}
			} else if (classes().stream().map(c -> c.getEStructuralFeature(name)).noneMatch(f -> f != null && fits.test(f))) {
				problem(element, attribute, name, "is " + wanted + " of no class of " + metamodel.getName());
			}
		}

		private List<EClass> classes() {
			return metamodel.getEClassifiers().stream().filter(EClass.class::isInstance).map(EClass.class::cast).toList();
		}

		private boolean isFeature(String name) {
			return classes().stream().anyMatch(c -> c.getEStructuralFeature(name) != null);
		}

		private void checkExpression(Element element, String attribute, String value) {
			if (value.startsWith("feature:")) {
				expressions++;
				String feature = value.substring("feature:".length());
				if (!isFeature(feature) && !FEATURE_INTERPRETER_EXTRAS.contains(feature)) {
					problem(element, attribute, value, "'" + feature + "' is a feature of no class of " + metamodel.getName());
				}
			} else if (value.startsWith("service:")) {
				expressions++;
				String call = value.substring("service:".length());
				checkCalls(element, attribute, value, new AqlText(call.contains("(") ? "self." + call : "self." + call + "()"));
			} else if (value.startsWith("aql:")) {
				expressions++;
				AqlText aql = new AqlText(value.substring("aql:".length()));
				checkNavigations(element, attribute, value, aql);
				checkCalls(element, attribute, value, aql);
				checkTypeLiterals(element, attribute, value, aql);
			} else if (value.startsWith("var:")) {
				expressions++;
			}
		}

		private void checkNavigations(Element element, String attribute, String value, AqlText aql) {
			for (AqlText.Navigation navigation : aql.navigations()) {
				boolean sirius = SIRIUS_NAVIGATIONS.getOrDefault(navigation.receiver(), Set.of()).contains(navigation.feature());
				if (!sirius && !isFeature(navigation.feature())) {
					problem(element, attribute, value, "navigates '" + navigation.feature() + "', a feature of no class of " + metamodel.getName());
				}
			}
		}

		private void checkCalls(Element element, String attribute, String value, AqlText aql) {
			for (AqlText.Call call : aql.calls()) {
				if (AQL_SERVICES.contains(call.name()) || isOperation(call)) {
					continue;
				}
				serviceCalls++;
				List<Method> named = services.stream().filter(m -> m.getName().equals(call.name())).toList();
				if (named.isEmpty()) {
					problem(element, attribute, value, "calls '" + call.name() + "', which no Java extension and no AQL service offers");
				} else if (named.stream().noneMatch(m -> m.getParameterCount() == call.arguments() + 1)) {
					problem(element, attribute, value, "calls '" + call.name() + "' with " + call.arguments()
							+ " argument(s) after the receiver, but the Java extension's takes " + (named.get(0).getParameterCount() - 1));
				}
			}
		}

		private boolean isOperation(AqlText.Call call) {
			return classes().stream().flatMap(c -> c.getEOperations().stream())
					.anyMatch(o -> o.getName().equals(call.name()) && o.getEParameters().size() == call.arguments());
		}

		private void checkTypeLiterals(Element element, String attribute, String value, AqlText aql) {
			for (AqlText.TypeLiteral literal : aql.typeLiterals()) {
				EClassifier classifier = literal.packageName().equals(metamodel.getName()) ? metamodel.getEClassifier(literal.className()) : null;
				if (classifier == null) {
					problem(element, attribute, value, "'" + literal.packageName() + "::" + literal.className() + "' names no type of " + metamodel.getName());
				}
			}
		}

		private void checkReferences(Element element, String attribute, String value) {
			if (!value.startsWith("//@")) {
				return;
			}
			ReferenceKind kind = REFERENCE_KINDS.get(attribute);
			for (String fragment : value.trim().split("\\s+")) {
				references++;
				VsmXml.Resolution resolution = VsmXml.resolve(vsm, fragment);
				if (resolution.element() == null) {
					problem(element, attribute, fragment, "refers to nothing in this file: the fragment " + resolution.failure());
				} else if (kind != null && !kind.accepts().test(resolution.element())) {
					problem(element, attribute, fragment, "must refer to " + kind.description() + ", not to " + VsmXml.describe(resolution.element()));
				}
			}
		}

		private void checkRequiredReferences(Element element) {
			String kind = element.getLocalName().equals("edgeMappings") ? "edgeMappings" : VsmXml.type(element);
			for (String attribute : REQUIRED_REFERENCES.getOrDefault(kind, List.of())) {
				if (element.getAttribute(attribute).isEmpty()) {
					problem(element, attribute, "", "is required");
				}
			}
		}
	}
}
