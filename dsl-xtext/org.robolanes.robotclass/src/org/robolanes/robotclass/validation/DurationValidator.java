package org.robolanes.robotclass.validation;

import org.eclipse.xtext.validation.AbstractDeclarativeValidator;
import org.eclipse.xtext.validation.Check;
import org.eclipse.xtext.validation.EValidatorRegistrar;
import org.robolanes.Duration;
import org.robolanes.RobolanesPackage.Literals;
import org.robolanes.analysis.IssueCodes;
import org.robolanes.edit.Labels;

/** Durations, wherever they are written: in robot classes and in sequences (both validators compose this one). */
public class DurationValidator extends AbstractDeclarativeValidator {

	@Check
	public void checkRange(Duration duration) {
		if (duration.isSetMaximum() && duration.getMaximum() < duration.getMinimum()) {
			error("A duration range goes from the shorter to the longer time: write '" + Labels.decimal(duration.getMaximum()) + " .. "
					+ Labels.decimal(duration.getMinimum()) + " " + duration.getUnit().getLiteral() + "'.", duration, Literals.DURATION__MAXIMUM,
					IssueCodes.INVALID_DURATION);
		}
	}

	/** Composed into the languages' validators, not registered on its own. */
	@Override
	public void register(EValidatorRegistrar registrar) {
	}
}
