package org.robolanes.design.vsm;

import java.lang.reflect.Method;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.function.Predicate;

import org.eclipse.emf.ecore.EClass;
import org.eclipse.emf.ecore.EClassifier;
import org.eclipse.emf.ecore.EPackage;
import org.eclipse.emf.ecore.EReference;
import org.eclipse.emf.ecore.EStructuralFeature;
import org.robolanes.design.vsm.SiriusVocabulary.Feature;
import org.robolanes.design.vsm.SiriusVocabulary.Kind;
import org.robolanes.design.vsm.SiriusVocabulary.SiriusClass;
import org.w3c.dom.Attr;
import org.w3c.dom.Document;
import org.w3c.dom.Element;
import org.w3c.dom.NamedNodeMap;

/**
 * Checks a Sirius viewpoint specification against Sirius's meta-model and against what it names
 * outside Sirius, which Sirius itself only finds out when someone opens a diagram:
 * <ul>
 * <li>every element and attribute is a feature of its Sirius class ({@link SiriusVocabulary}),
 * contained classes fit, enumeration values and system colours exist, required features are set;
 * a region container ({@code HorizontalStack}, {@code VerticalStack}) holds no nodes;</li>
 * <li>type names ({@code domainClass}, {@code typeName}, AQL type literals) name classes of the meta-model;</li>
 * <li>feature names ({@code SetValue}/{@code Unset.featureName}, {@code CreateInstance.referenceName}
 * and the navigations in AQL expressions) exist in the meta-model, on the class itself where the
 * context is known (inside a {@code CreateInstance});</li>
 * <li>references to elements of the file itself ({@code [name='…']} fragments) resolve, to an element
 * of the class the reference wants (a mapping for {@code sourceMapping}, a delete tool for
 * {@code deletionDescription});</li>
 * <li>services called from AQL are public methods of the Java extensions, with the receiver as first parameter.</li>
 * </ul>
 * Expressions are read as text: a navigation is {@code .name} not followed by {@code (}, a call is
 * {@code .name(} or {@code ->name(}. Sirius's own model is not at hand, so its navigations are allowed
 * by name ({@link #SIRIUS_NAVIGATIONS}), as are AQL's standard services ({@link #AQL_SERVICES}).
 */
final class VsmChecker {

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

	/** Model operations that run their sub-operations in their own context. */
	private static final Set<String> CONTEXT_PRESERVING = Set.of("SetValue", "Unset", "If", "Let");

	/** What the feature interpreter ({@code feature:}) offers besides the meta-model's features. */
	private static final Set<String> FEATURE_INTERPRETER_EXTRAS = Set.of("eContents", "eAllContents", "eContainer", "eClass", "eCrossReferences");

	private static final String SYSTEM_COLOR = "environment:/viewpoint#//@systemColors/@entries[name='";

	private final EPackage metamodel;
	private final SiriusVocabulary sirius;
	private final ClassLoader classLoader;

	/** Checks against this meta-model and Sirius's; Java extensions are loaded through the given class loader. */
	VsmChecker(EPackage metamodel, SiriusVocabulary sirius, ClassLoader classLoader) {
		this.metamodel = metamodel;
		this.sirius = sirius;
		this.classLoader = classLoader;
	}

	public Result check(Document vsm) {
		return new Run(vsm).result();
	}

	/** One check of one document: collects problems and counts. */
	private final class Run {

		private final Document vsm;
		/** The Sirius class of each element whose class is known. */
		private final Map<Element, SiriusClass> classes = new HashMap<>();
		private final List<String> problems = new ArrayList<>();
		private final List<Method> services = new ArrayList<>();
		private int expressions;
		private int references;
		private int serviceCalls;

		Run(Document vsm) {
			this.vsm = vsm;
		}

		Result result() {
			Element root = vsm.getDocumentElement();
			checkStructure(root, sirius.className(root.getNamespaceURI(), root.getLocalName()), "the root element");
			List<Element> elements = VsmXml.elements(vsm);
			elements.stream().filter(e -> e.getLocalName().equals("ownedJavaExtensions")).forEach(this::loadServices);
			for (Element element : elements) {
				checkMetamodelReference(element);
				checkClassName(element, "domainClass");
				checkClassName(element, "typeName");
				checkOperationFeatures(element);
				checkRegionContainer(element);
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

		/**
		 * The element against Sirius's meta-model, then its children: its class exists ({@code wanted} is
		 * the class its containing feature declares, or its xsi:type's), every attribute and child element is
		 * a feature of that class, enumeration values are literals, contained classes fit the feature's type,
		 * required features are there, and colours are Sirius's system colours.
		 */
		private void checkStructure(Element element, String className, String declaredBy) {
			SiriusClass type = className == null ? null : sirius.get(className);
			if (type == null) {
				problem(element, "xsi:type", element.getAttributeNS(VsmXml.XSI, "type"), "is not a class of Sirius's specification meta-model"
						+ " that sirius-metamodel.txt knows (" + declaredBy + ")");
				return;
			}
			classes.put(element, type);
			NamedNodeMap attributes = element.getAttributes();
			for (int i = 0; i < attributes.getLength(); i++) {
				Attr attribute = (Attr) attributes.item(i);
				if (attribute.getNamespaceURI() == null) {
					checkAttribute(element, type, attribute.getLocalName(), attribute.getValue());
				}
			}
			for (Element child : VsmXml.children(element, null)) {
				Feature feature = type.features().get(child.getLocalName());
				if (feature == null) {
					problem(child, "<" + child.getLocalName() + ">", "", type.simpleName() + " has no feature '" + child.getLocalName() + "'");
				} else if (feature.kind() == Kind.ATTRIBUTE) {
					checkLiteral(child, feature, child.getTextContent().strip());
				} else {
					checkChild(child, feature);
				}
			}
			for (Feature feature : type.features().values()) {
				if (feature.required() && element.getAttribute(feature.name()).isEmpty() && VsmXml.children(element, feature.name()).isEmpty()) {
					problem(element, feature.name(), "", "is required on " + type.simpleName());
				}
			}
		}

		private void checkAttribute(Element element, SiriusClass type, String name, String value) {
			Feature feature = type.features().get(name);
			if (feature == null) {
				problem(element, name, value, type.simpleName() + " has no feature '" + name + "'");
			} else if (feature.kind() == Kind.CONTAINS) {
				problem(element, name, value, "is a containment, written as child elements, not as an attribute");
			} else if (feature.kind() == Kind.ATTRIBUTE) {
				for (String literal : feature.many() ? value.trim().split("\\s+") : new String[] { value }) {
					checkLiteral(element, feature, literal);
				}
			}
		}

		private void checkLiteral(Element element, Feature feature, String value) {
			List<String> literals = sirius.literals(feature.type());
			if (literals != null && !literals.contains(value)) {
				problem(element, feature.name(), value, "is not one of " + String.join(", ", literals));
			}
		}

		private void checkChild(Element child, Feature feature) {
			String xsiType = child.getAttributeNS(VsmXml.XSI, "type");
			String className = xsiType.isEmpty() ? feature.type()
					: sirius.className(child.lookupNamespaceURI(xsiType.substring(0, Math.max(0, xsiType.indexOf(':')))), xsiType.substring(xsiType.indexOf(':') + 1));
			if (feature.kind() == Kind.REFERS) {
				checkHref(child, feature, className);
				return;
			}
			SiriusClass type = className == null ? null : sirius.get(className);
			if (type != null && !type.isA(feature.type())) {
				problem(child, "xsi:type", xsiType, "a " + type.simpleName() + " is not a " + simpleName(feature.type()) + ", which "
						+ child.getLocalName() + " holds");
			}
			checkStructure(child, className, "in " + child.getLocalName() + ", which holds " + simpleName(feature.type()));
		}

		/** A cross reference written as an element with an href: to the meta-model, or to one of Sirius's system colours. */
		private void checkHref(Element child, Feature feature, String className) {
			String href = child.getAttribute("href");
			SiriusClass type = className == null ? null : sirius.get(className);
			if (href.isEmpty()) {
				problem(child, "href", href, "a reference needs an href");
			} else if (type != null && !type.isA(feature.type())) {
				problem(child, "xsi:type", className, "a " + type.simpleName() + " is not a " + simpleName(feature.type()));
			} else if (href.startsWith("environment:") && !(href.startsWith(SYSTEM_COLOR) && href.endsWith("']")
					&& sirius.isSystemColor(href.substring(SYSTEM_COLOR.length(), href.length() - 2)))) {
				problem(child, "href", href, "names no system colour of Sirius");
			}
		}

		/** Sirius draws a stack's sub-containers as its regions and has no place for nodes directly inside it. */
		private void checkRegionContainer(Element element) {
			String presentation = element.getAttribute("childrenPresentation");
			if ((presentation.equals("HorizontalStack") || presentation.equals("VerticalStack"))
					&& !VsmXml.children(element, "subNodeMappings").isEmpty()) {
				problem(element, "childrenPresentation", presentation, "a region container holds regions (sub-containers) only, not "
						+ VsmXml.describe(VsmXml.children(element, "subNodeMappings").get(0)));
			}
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
			SiriusClass owner = classes.get(element);
			Feature feature = owner == null ? null : owner.features().get(attribute);
			for (String fragment : value.trim().split("\\s+")) {
				references++;
				VsmXml.Resolution resolution = VsmXml.resolve(vsm, fragment);
				SiriusClass target = resolution.element() == null ? null : classes.get(resolution.element());
				if (resolution.element() == null) {
					problem(element, attribute, fragment, "refers to nothing in this file: the fragment " + resolution.failure());
				} else if (feature != null && feature.type() != null && target != null && !target.isA(feature.type())) {
					problem(element, attribute, fragment, "refers to " + VsmXml.describe(resolution.element()) + ", a " + target.simpleName()
							+ ", where a " + simpleName(feature.type()) + " is needed");
				}
			}
		}
	}

	private static String simpleName(String className) {
		return className.substring(className.lastIndexOf('.') + 1);
	}
}
