package org.robolanes.design.vsm;

import java.io.IOException;
import java.io.InputStream;
import java.util.ArrayList;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import javax.xml.XMLConstants;
import javax.xml.parsers.DocumentBuilderFactory;
import javax.xml.parsers.ParserConfigurationException;

import org.eclipse.emf.common.util.URI;
import org.w3c.dom.Document;
import org.w3c.dom.Element;
import org.w3c.dom.Node;
import org.xml.sax.SAXException;

/**
 * A Sirius viewpoint specification (.odesign) read as plain XML, and the URI fragments with which it
 * refers to its own elements: {@code //@ownedViewpoints[name='RoboLanes']/@defaultLayer/@toolSections.0}.
 */
final class VsmXml {

	static final String XSI = "http://www.w3.org/2001/XMLSchema-instance";

	private static final Pattern SEGMENT = Pattern.compile("@(\\w+)(?:\\[name='([^']*)'\\]|\\.(\\d+))?");

	private VsmXml() {
	}

	/** Parses without DOCTYPEs, external entities or XInclude: a specification needs none of them. */
	static Document parse(InputStream in) throws IOException {
		try {
			DocumentBuilderFactory factory = DocumentBuilderFactory.newInstance();
			factory.setNamespaceAware(true);
			factory.setFeature("http://apache.org/xml/features/disallow-doctype-decl", true);
			factory.setFeature("http://xml.org/sax/features/external-general-entities", false);
			factory.setFeature("http://xml.org/sax/features/external-parameter-entities", false);
			factory.setFeature("http://apache.org/xml/features/nonvalidating/load-external-dtd", false);
			factory.setAttribute(XMLConstants.ACCESS_EXTERNAL_DTD, "");
			factory.setAttribute(XMLConstants.ACCESS_EXTERNAL_SCHEMA, "");
			factory.setXIncludeAware(false);
			factory.setExpandEntityReferences(false);
			return factory.newDocumentBuilder().parse(in);
		} catch (ParserConfigurationException | SAXException e) {
			throw new IOException("Not a well-formed, self-contained .odesign: " + e.getMessage(), e);
		}
	}

	/** Every element, in document order. */
	static List<Element> elements(Document document) {
		List<Element> all = new ArrayList<>();
		collect(document.getDocumentElement(), all);
		return all;
	}

	private static void collect(Element element, List<Element> all) {
		all.add(element);
		children(element, null).forEach(child -> collect(child, all));
	}

	/** The child elements, or those of one feature (the element name), in document order. */
	static List<Element> children(Element parent, String feature) {
		List<Element> children = new ArrayList<>();
		for (Node node = parent.getFirstChild(); node != null; node = node.getNextSibling()) {
			if (node instanceof Element child && (feature == null || feature.equals(child.getLocalName()))) {
				children.add(child);
			}
		}
		return children;
	}

	/** {@code NodeCreationDescription} for {@code xsi:type="tool:NodeCreationDescription"}; empty if untyped. */
	static String type(Element element) {
		String type = element.getAttributeNS(XSI, "type");
		return type.substring(type.indexOf(':') + 1);
	}

	/** How a problem names an element: {@code subNodeMappings 'Action'}. */
	static String describe(Element element) {
		String name = element.getAttribute("name");
		return element.getLocalName() + (name.isEmpty() ? "" : " '" + name + "'");
	}

	/**
	 * The element a same-file fragment ({@code //@a[name='x']/@b.0/@c}) points at, or a sentence saying
	 * why there is none. Keys are URI-encoded, as EMF writes them ({@code Lane%20Diagram}).
	 */
	static Resolution resolve(Document document, String fragment) {
		if (!fragment.startsWith("//")) {
			return Resolution.failed("is not a fragment of this file");
		}
		Element current = document.getDocumentElement();
		for (String segment : fragment.substring(2).split("/")) {
			Matcher matcher = SEGMENT.matcher(segment);
			if (!matcher.matches()) {
				return Resolution.failed("has a malformed segment '" + segment + "'");
			}
			List<Element> candidates = children(current, matcher.group(1));
			if (matcher.group(2) != null) {
				String name = URI.decode(matcher.group(2));
				candidates = candidates.stream().filter(candidate -> name.equals(candidate.getAttribute("name"))).toList();
			} else if (matcher.group(3) != null) {
				int index = Integer.parseInt(matcher.group(3));
				candidates = index < candidates.size() ? List.of(candidates.get(index)) : List.of();
			}
			if (candidates.size() != 1) {
				return Resolution.failed((candidates.isEmpty() ? "names nothing at '" : "is ambiguous at '") + segment + "'");
			}
			current = candidates.get(0);
		}
		return new Resolution(current, null);
	}

	/** A resolved element, or why resolution failed. */
	record Resolution(Element element, String failure) {
		static Resolution failed(String why) {
			return new Resolution(null, why);
		}
	}
}
