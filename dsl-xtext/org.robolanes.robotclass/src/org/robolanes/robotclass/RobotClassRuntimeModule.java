package org.robolanes.robotclass;

import org.eclipse.xtext.conversion.IValueConverterService;
import org.eclipse.xtext.linking.impl.LinkingDiagnosticMessageProvider;
import org.eclipse.xtext.parser.IParser;
import org.eclipse.xtext.validation.IDiagnosticConverter;
import org.eclipse.xtext.parser.antlr.ISyntaxErrorMessageProvider;
import org.robolanes.robotclass.conversion.DurationValueConverters;
import org.robolanes.robotclass.diagnostics.RoboLanesDiagnosticConverter;
import org.robolanes.robotclass.diagnostics.RoboLanesLinkingDiagnosticMessageProvider;
import org.robolanes.robotclass.diagnostics.RoboLanesSyntaxErrorMessageProvider;
import org.robolanes.robotclass.parser.BoundedRobotClassParser;

/** Services of the robot-class language beyond the generated defaults. */
public class RobotClassRuntimeModule extends AbstractRobotClassRuntimeModule {

	public Class<? extends LinkingDiagnosticMessageProvider> bindLinkingDiagnosticMessageProvider() {
		return RoboLanesLinkingDiagnosticMessageProvider.class;
	}

	public Class<? extends IDiagnosticConverter> bindIDiagnosticConverter() {
		return RoboLanesDiagnosticConverter.class;
	}

	public Class<? extends ISyntaxErrorMessageProvider> bindISyntaxErrorMessageProvider() {
		return RoboLanesSyntaxErrorMessageProvider.class;
	}

	@Override
	public Class<? extends IParser> bindIParser() {
		return BoundedRobotClassParser.class;
	}

	@Override
	public Class<? extends IValueConverterService> bindIValueConverterService() {
		return DurationValueConverters.class;
	}
}
