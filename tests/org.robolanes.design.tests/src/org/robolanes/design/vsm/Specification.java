package org.robolanes.design.vsm;

import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;

import org.eclipse.core.runtime.Platform;
import org.eclipse.emf.common.util.URI;
import org.eclipse.emf.ecore.EPackage;
import org.eclipse.emf.ecore.resource.Resource;
import org.eclipse.emf.ecore.resource.ResourceSet;
import org.eclipse.emf.ecore.resource.impl.ResourceSetImpl;
import org.eclipse.emf.ecore.xmi.impl.EcoreResourceFactoryImpl;
import org.osgi.framework.FrameworkUtil;
import org.robolanes.design.RoboLanesDesignPlugin;
import org.w3c.dom.Document;

/** The shipped specification and the project's meta-model, as the checker's tests read them: from the installed bundles. */
final class Specification {

	private Specification() {
	}

	/** description/robolanes.odesign, as packaged in org.robolanes.design. */
	static String text() throws IOException {
		try (InputStream in = FrameworkUtil.getBundle(RoboLanesDesignPlugin.class).getEntry("description/robolanes.odesign").openStream()) {
			return new String(in.readAllBytes(), StandardCharsets.UTF_8);
		}
	}

	static Document parse(String text) throws IOException {
		return VsmXml.parse(new ByteArrayInputStream(text.getBytes(StandardCharsets.UTF_8)));
	}

	/** model/robolanes.ecore from org.robolanes.model: the file the meta-model is generated from. */
	static EPackage metamodel() throws IOException {
		ResourceSet resourceSet = new ResourceSetImpl();
		resourceSet.getResourceFactoryRegistry().getExtensionToFactoryMap().put("ecore", new EcoreResourceFactoryImpl());
		URI uri = URI.createURI(Platform.getBundle("org.robolanes.model").getEntry("model/robolanes.ecore").toString());
		Resource ecore = resourceSet.getResource(uri, true);
		return (EPackage) ecore.getContents().get(0);
	}

	static VsmChecker.Result check(String text) throws IOException {
		return new VsmChecker(metamodel(), SiriusVocabulary.shipped(), Specification.class.getClassLoader()).check(parse(text));
	}
}
