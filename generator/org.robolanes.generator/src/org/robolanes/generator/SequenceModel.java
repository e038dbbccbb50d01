package org.robolanes.generator;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;

import org.eclipse.emf.ecore.resource.Resource;
import org.eclipse.epsilon.emc.emf.InMemoryEmfModel;
import org.robolanes.RobolanesPackage;
import org.robolanes.Sequence;

/**
 * The sequence and its robot class as one model named "Model": exactly those two resources, not
 * whatever else the resource set holds (other robot classes of the folder, for one).
 */
final class SequenceModel extends InMemoryEmfModel {

	private final List<Resource> resources;

	/**
	 * Epsilon evaluates an operation's context type again for every template it runs, and each time
	 * asks the model whether the type name is ambiguous, a search of the whole meta-model. The
	 * meta-model does not change during a generation, so neither does the answer.
	 */
	private final Map<String, AmbiguityCheckResult> ambiguity = new ConcurrentHashMap<>();

	SequenceModel(Sequence sequence) {
		// No container listener: templates only read, and the model must stay free of Epsilon adapters.
		super("Model", sequence.eResource(), List.of(RobolanesPackage.eINSTANCE), false);
		resources = new ArrayList<>(List.of(sequence.eResource()));
		if (sequence.getRobotClass() != null && sequence.getRobotClass().eResource() != sequence.eResource()) {
			resources.add(sequence.getRobotClass().eResource());
		}
	}

	@Override
	protected List<Resource> getResources() {
		return resources;
	}

	@Override
	public AmbiguityCheckResult checkAmbiguity(String type) {
		return ambiguity.computeIfAbsent(type, super::checkAmbiguity);
	}
}
