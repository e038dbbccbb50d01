package org.robolanes.design;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import java.util.List;
import java.util.Map;
import java.util.stream.Collectors;

import org.eclipse.core.runtime.IConfigurationElement;
import org.eclipse.core.runtime.Platform;
import org.eclipse.core.runtime.Plugin;
import org.eclipse.emf.common.util.URI;
import org.eclipse.emf.ecore.resource.Resource;
import org.eclipse.emf.ecore.resource.ResourceSet;
import org.eclipse.emf.ecore.resource.impl.ResourceSetImpl;
import org.eclipse.xtext.resource.XtextResource;
import org.junit.jupiter.api.Test;
import org.osgi.framework.Bundle;
import org.osgi.framework.Constants;
import org.osgi.framework.FrameworkUtil;
import org.osgi.framework.wiring.BundleWiring;
import org.robolanes.Action;
import org.robolanes.Sequence;

/** The bundle as Eclipse installs it: it resolves and starts without Sirius, and declares what Sirius and EMF look for. */
class InstallationTest {

	private final Bundle bundle = FrameworkUtil.getBundle(RoboLanesDesignPlugin.class);

	@Test
	void theBundleResolvesAndStartsWhereSiriusIsMissing() {
		assertNull(Platform.getBundle("org.eclipse.sirius"), "this test runtime must not contain Sirius");
		assertEquals("org.robolanes.design", bundle.getSymbolicName());
		assertTrue((bundle.getState() & (Bundle.RESOLVED | Bundle.STARTING | Bundle.ACTIVE)) != 0, "state " + bundle.getState());
		List<String> packagesFromSirius = bundle.adapt(BundleWiring.class).getRequiredWires("osgi.wiring.package").stream()
				.map(wire -> (String) wire.getCapability().getAttributes().get("osgi.wiring.package"))
				.filter(name -> name.startsWith("org.eclipse.sirius")).toList();
		assertEquals(List.of(), packagesFromSirius);
	}

	@Test
	void theManifestMakesTheComponentClassTheLazilyStartedActivator() {
		assertEquals(RoboLanesDesignPlugin.class.getName(), bundle.getHeaders().get(Constants.BUNDLE_ACTIVATOR));
		assertEquals(Constants.ACTIVATION_LAZY, bundle.getHeaders().get(Constants.BUNDLE_ACTIVATIONPOLICY));
		assertTrue(Plugin.class.isAssignableFrom(RoboLanesDesignPlugin.class));
		String imports = bundle.getHeaders().get(Constants.IMPORT_PACKAGE);
		assertTrue(imports.contains(SiriusViewpointRegistry.CLASS_NAME.substring(0, SiriusViewpointRegistry.CLASS_NAME.lastIndexOf('.'))
				+ ";resolution:=optional"), imports);
	}

	/** The extension point is Sirius's, absent here, so the registry does not list it: read plugin.xml itself. */
	@Test
	void pluginXmlNamesTheActivatorAsTheSiriusComponent() throws Exception {
		try (var in = bundle.getEntry("plugin.xml").openStream()) {
			String pluginXml = new String(in.readAllBytes(), java.nio.charset.StandardCharsets.UTF_8);
			assertTrue(pluginXml.contains("point=\"org.eclipse.sirius.componentization\""), pluginXml);
			assertTrue(pluginXml.contains("class=\"" + RoboLanesDesignPlugin.class.getName() + "\""), pluginXml);
		}
	}

	@Test
	void emfOpensSequencesAndRobotClassesThroughTheFactoryThisBundleRegisters() throws Exception {
		Map<String, IConfigurationElement> parsers = Arrays
				.stream(Platform.getExtensionRegistry().getConfigurationElementsFor("org.eclipse.emf.ecore.extension_parser"))
				.filter(element -> element.getContributor().getName().equals(bundle.getSymbolicName()))
				.collect(Collectors.toMap(element -> element.getAttribute("type"), element -> element));
		assertEquals(java.util.Set.of("lanes", "robotclass"), parsers.keySet());

		ResourceSet resourceSet = new ResourceSetImpl();
		for (var parser : parsers.entrySet()) {
			resourceSet.getResourceFactoryRegistry().getExtensionToFactoryMap().put(parser.getKey(),
					parser.getValue().createExecutableExtension("class"));
		}
		Resource resource = resourceSet.getResource(
				URI.createFileURI(Examples.folder().resolve("service-robot/grasp.lanes").toAbsolutePath().toString()), true);
		assertInstanceOf(XtextResource.class, resource);
		Sequence grasp = (Sequence) resource.getContents().get(0);
		assertEquals("ServiceRobot", grasp.getRobotClass().getName());
		assertEquals(List.of("Base", "LeftArm", "LeftArm", "LeftArm"),
				grasp.getActions().stream().map(Action::getLane).map(lane -> lane.getName()).toList());
	}
}
